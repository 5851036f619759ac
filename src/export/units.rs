//! The SI base-unit exponents of every unit the models use (Modelica's conventions: `rad`
//! only in angles, angular rates and `N.m.s/rad`).

/// Exponents of kg, m, s, A, K, mol, cd, rad.
pub fn base_unit(name: &str) -> Option<[i32; 8]> {
    //                       kg  m   s  A  K mol cd rad
    Some(match name {
        "1" => [0, 0, 0, 0, 0, 0, 0, 0],
        "m" => [0, 1, 0, 0, 0, 0, 0, 0],
        "m/s" => [0, 1, -1, 0, 0, 0, 0, 0],
        "m/s2" => [0, 1, -2, 0, 0, 0, 0, 0],
        "m3" => [0, 3, 0, 0, 0, 0, 0, 0],
        "rad" => [0, 0, 0, 0, 0, 0, 0, 1],
        "rad/s" => [0, 0, -1, 0, 0, 0, 0, 1],
        "rad/s2" => [0, 0, -2, 0, 0, 0, 0, 1],
        "s" => [0, 0, 1, 0, 0, 0, 0, 0],
        "1/s" => [0, 0, -1, 0, 0, 0, 0, 0],
        "1/s2" => [0, 0, -2, 0, 0, 0, 0, 0],
        "kg" => [1, 0, 0, 0, 0, 0, 0, 0],
        "kg.m2" => [1, 2, 0, 0, 0, 0, 0, 0],
        "N.m" => [1, 2, -2, 0, 0, 0, 0, 0],
        "J" => [1, 2, -2, 0, 0, 0, 0, 0],
        "N.m.s/rad" => [1, 2, -1, 0, 0, 0, 0, -1],
        _ => return None,
    })
}

pub const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// The FMI 3.0 declared type of a unit (`<Float64Type name=... quantity=... unit=...>`): a
/// quantity name per unit the models use.
pub fn quantity(unit: &str) -> Option<&'static str> {
    Some(match unit {
        "1" => "Dimensionless",
        "m" => "Length",
        "m/s" => "Velocity",
        "m/s2" => "Acceleration",
        "m3" => "LengthCubed",
        "rad" => "Angle",
        "rad/s" => "AngularVelocity",
        "rad/s2" => "AngularAcceleration",
        "s" => "Time",
        "1/s" => "Rate",
        "1/s2" => "RateSquared",
        "kg" => "Mass",
        "kg.m2" => "MomentOfInertia",
        "N.m" => "Torque",
        "J" => "Energy",
        "N.m.s/rad" => "RotationalDampingCoefficient",
        _ => return None,
    })
}
