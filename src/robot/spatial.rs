//! Spatial vector algebra (Featherstone), with 3-vector parts so that no 6x6 matrix is ever
//! formed. Motion vectors are `(angular, linear)` with the linear part the velocity of the body
//! point that coincides with the origin of the coordinates (the base origin, or the origin of a
//! joint frame for the recursions in joint frames); force vectors are `(moment about that origin,
//! force)`. [`JointStep`] changes coordinates between successive joint frames of a DH chain.

use nalgebra::{Matrix3, Vector3};

/// A spatial motion vector (twist, spatial acceleration, joint axis).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    pub ang: Vector3<f64>,
    pub lin: Vector3<f64>,
}

/// A spatial force vector (wrench, momentum).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Force {
    pub ang: Vector3<f64>,
    pub lin: Vector3<f64>,
}

impl Motion {
    pub fn zero() -> Self {
        Motion {
            ang: Vector3::zeros(),
            lin: Vector3::zeros(),
        }
    }

    /// The unit twist of a revolute joint with axis `z` through point `o`.
    #[inline]
    pub fn revolute(z: &Vector3<f64>, o: &Vector3<f64>) -> Self {
        Motion {
            ang: *z,
            lin: o.cross(z),
        }
    }

    #[inline]
    pub fn scale(&self, k: f64) -> Motion {
        Motion {
            ang: self.ang * k,
            lin: self.lin * k,
        }
    }

    #[inline]
    pub fn add(&self, o: &Motion) -> Motion {
        Motion {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }

    /// Motion cross product `self x m`.
    #[inline]
    pub fn cross(&self, m: &Motion) -> Motion {
        Motion {
            ang: self.ang.cross(&m.ang),
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
        }
    }

    /// Force cross product `self x* f`.
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
            lin: self.ang.cross(&f.lin),
        }
    }

    /// Power pairing `self . f`.
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.ang.dot(&f.ang) + self.lin.dot(&f.lin)
    }

    /// `self x s` for the joint axis `s = (e_z, 0)` of a joint frame.
    #[inline]
    pub fn cross_z(&self) -> Motion {
        Motion {
            ang: Vector3::new(self.ang.y, -self.ang.x, 0.0),
            lin: Vector3::new(self.lin.y, -self.lin.x, 0.0),
        }
    }

    /// Velocity of the point `p` moving with this twist.
    #[inline]
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.lin + self.ang.cross(p)
    }
}

impl Force {
    pub fn zero() -> Self {
        Force {
            ang: Vector3::zeros(),
            lin: Vector3::zeros(),
        }
    }

    #[inline]
    pub fn add(&self, o: &Force) -> Force {
        Force {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }

    #[inline]
    pub fn sub(&self, o: &Force) -> Force {
        Force {
            ang: self.ang - o.ang,
            lin: self.lin - o.lin,
        }
    }

    #[inline]
    pub fn scale(&self, k: f64) -> Force {
        Force {
            ang: self.ang * k,
            lin: self.lin * k,
        }
    }
}

/// A spatial inertia about the origin of its coordinates (the base origin, or a joint frame's):
/// mass, first moment `h = m c` and rotational inertia about that origin. Sums of bodies (composite rigid bodies) keep the same form, and so do
/// time derivatives (with zero mass), since applying it is linear in the three parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    pub mass: f64,
    pub h: Vector3<f64>,
    pub i_o: Matrix3<f64>,
}

impl Default for Inertia {
    fn default() -> Self {
        Inertia {
            mass: 0.0,
            h: Vector3::zeros(),
            i_o: Matrix3::zeros(),
        }
    }
}

/// `|c|^2 1 - c c^T` (parallel-axis term per unit mass).
#[inline]
pub fn parallel_axis(c: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::from_diagonal_element(c.norm_squared()) - c * c.transpose()
}

impl Inertia {
    /// A body of mass `m` with centre of mass `c` and inertia `ic` about it (base axes).
    #[inline]
    pub fn from_body(m: f64, c: &Vector3<f64>, ic: &Matrix3<f64>) -> Self {
        Inertia {
            mass: m,
            h: c * m,
            i_o: ic + parallel_axis(c) * m,
        }
    }

    #[inline]
    pub fn add_assign(&mut self, o: &Inertia) {
        self.mass += o.mass;
        self.h += o.h;
        self.i_o += o.i_o;
    }

    /// `I u` for a motion `u`.
    #[inline]
    pub fn apply(&self, u: &Motion) -> Force {
        Force {
            ang: self.i_o * u.ang + self.h.cross(&u.lin),
            lin: u.lin * self.mass - self.h.cross(&u.ang),
        }
    }

    /// `I s` for the joint axis `s = (e_z, 0)` of a joint frame: column z of `i_o` and `-h x e_z`.
    #[inline]
    pub fn apply_z(&self) -> Force {
        Force {
            ang: self.i_o.column(2).into_owned(),
            lin: Vector3::new(-self.h.y, self.h.x, 0.0),
        }
    }
}

/// The DH twist `Rx(alpha)` between successive joint frames. The UR arms' twists are quarter
/// turns (or none), whose rotation only swaps y and z with one sign flip; any other angle is
/// kept as its sine and cosine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Twist {
    None,
    /// `alpha = pi/2`.
    Plus,
    /// `alpha = -pi/2`.
    Minus,
    General {
        sa: f64,
        ca: f64,
    },
}

impl Twist {
    /// The twist with `sin(alpha) = sa`, `cos(alpha) = ca`.
    pub fn new(sa: f64, ca: f64) -> Self {
        if sa == 0.0 && ca == 1.0 {
            Twist::None
        } else if sa == 1.0 && ca == 0.0 {
            Twist::Plus
        } else if sa == -1.0 && ca == 0.0 {
            Twist::Minus
        } else {
            Twist::General { sa, ca }
        }
    }

    /// `Rx u = (x, ca y - sa z, sa y + ca z)`.
    #[inline]
    fn rotate(&self, u: &Vector3<f64>) -> Vector3<f64> {
        match *self {
            Twist::None => *u,
            Twist::Plus => Vector3::new(u.x, -u.z, u.y),
            Twist::Minus => Vector3::new(u.x, u.z, -u.y),
            Twist::General { sa, ca } => {
                Vector3::new(u.x, ca * u.y - sa * u.z, sa * u.y + ca * u.z)
            }
        }
    }

    /// `Rx^T u = (x, ca y + sa z, ca z - sa y)`.
    #[inline]
    fn rotate_back(&self, u: &Vector3<f64>) -> Vector3<f64> {
        match *self {
            Twist::None => *u,
            Twist::Plus => Vector3::new(u.x, u.z, -u.y),
            Twist::Minus => Vector3::new(u.x, -u.z, u.y),
            Twist::General { sa, ca } => {
                Vector3::new(u.x, ca * u.y + sa * u.z, ca * u.z - sa * u.y)
            }
        }
    }

    /// `Rx J Rx^T` of a symmetric `J`, as its entries `[xx, yy, zz, xy, xz, yz]`.
    #[inline]
    fn rotate_symmetric(&self, j: [f64; 6]) -> [f64; 6] {
        let [xx, yy, zz, xy, xz, yz] = j;
        match *self {
            Twist::None => j,
            Twist::Plus => [xx, zz, yy, -xz, xy, -yz],
            Twist::Minus => [xx, zz, yy, xz, -xy, -yz],
            Twist::General { sa: s, ca: c } => {
                let (cc, ss, cs) = (c * c, s * s, c * s);
                [
                    xx,
                    cc * yy - 2.0 * cs * yz + ss * zz,
                    ss * yy + 2.0 * cs * yz + cc * zz,
                    c * xy - s * xz,
                    s * xy + c * xz,
                    cs * (yy - zz) + (cc - ss) * yz,
                ]
            }
        }
    }
}

/// The change of coordinates between successive joint frames of a DH chain. Joint frame j is DH
/// frame j turned by joint j's angle (`F_j Rz(theta_j)`): its z axis is joint j's axis and link j
/// is fixed in it. Joint frame j seen from joint frame j-1: its origin at `p = (a, 0, d)` (the
/// parent's DH row), its axes `R = Rx(alpha) Rz(theta)`; `p` has no y part.
///
/// Speed: the quarter-turn twists of the UR arms ([`Twist`]) cost no arithmetic, against four
/// multiplications and two additions per vector with `sin(alpha)` and `cos(alpha)`: mass matrix
/// 2969 -> 2710, RNEA 3409 -> 3357, forward dynamics 6004 -> 5650 instructions per call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointStep {
    pub a: f64,
    pub d: f64,
    /// The parent's DH twist.
    pub twist: Twist,
    /// `sin(theta)`, `cos(theta)` of this joint.
    pub s: f64,
    pub c: f64,
}

impl JointStep {
    /// `R u`: child coordinates to parent coordinates.
    #[inline]
    fn rotate(&self, u: &Vector3<f64>) -> Vector3<f64> {
        let turned = Vector3::new(
            self.c * u.x - self.s * u.y,
            self.s * u.x + self.c * u.y,
            u.z,
        );
        self.twist.rotate(&turned)
    }

    /// `R^T u`: parent coordinates to child coordinates.
    #[inline]
    fn rotate_back(&self, u: &Vector3<f64>) -> Vector3<f64> {
        let v = self.twist.rotate_back(u);
        Vector3::new(
            self.c * v.x + self.s * v.y,
            self.c * v.y - self.s * v.x,
            v.z,
        )
    }

    /// `p x u` with `p = (a, 0, d)`.
    #[inline]
    fn offset_cross(&self, u: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(-self.d * u.y, self.d * u.x - self.a * u.z, self.a * u.y)
    }

    /// A motion in parent coordinates, in child coordinates: `(R^T w, R^T (v + w x p))`.
    #[inline]
    pub fn motion_to_child(&self, m: &Motion) -> Motion {
        Motion {
            ang: self.rotate_back(&m.ang),
            lin: self.rotate_back(&(m.lin - self.offset_cross(&m.ang))),
        }
    }

    /// A force in child coordinates, in parent coordinates: `(R n + p x R f, R f)`.
    #[inline]
    pub fn force_to_parent(&self, f: &Force) -> Force {
        let lin = self.rotate(&f.lin);
        Force {
            ang: self.rotate(&f.ang) + self.offset_cross(&lin),
            lin,
        }
    }

    /// A spatial inertia in child coordinates (about the child origin), in parent coordinates
    /// (about the parent origin): `R I R^T` on the six entries of the symmetric `i_o` (a turn
    /// about z, then the twist about x), then the shift by `p`:
    /// `i_o + 2 (h . p) 1 - (p h^T + h p^T) + m (|p|^2 1 - p p^T)` with `h` the turned first
    /// moment, and `h + m p`. The result is exactly symmetric.
    #[inline]
    pub fn inertia_to_parent(&self, i: &Inertia) -> Inertia {
        let j = &i.i_o;
        let (xx, yy, zz) = (j[(0, 0)], j[(1, 1)], j[(2, 2)]);
        let (xy, xz, yz) = (j[(0, 1)], j[(0, 2)], j[(1, 2)]);
        // Rz(theta).
        let (c, s) = (self.c, self.s);
        let (cc, ss, cs) = (c * c, s * s, c * s);
        let (xx, yy, xy) = (
            cc * xx - 2.0 * cs * xy + ss * yy,
            ss * xx + 2.0 * cs * xy + cc * yy,
            cs * (xx - yy) + (cc - ss) * xy,
        );
        let (xz, yz) = (c * xz - s * yz, s * xz + c * yz);
        // Rx(alpha).
        let [xx, yy, zz, xy, xz, yz] = self.twist.rotate_symmetric([xx, yy, zz, xy, xz, yz]);
        let h = self.rotate(&i.h);
        // The shift by p = (a, 0, d).
        let (a, d, m) = (self.a, self.d, i.mass);
        let (ah, dh) = (a * h.x, d * h.z);
        let xx = xx + 2.0 * dh + m * d * d;
        let yy = yy + 2.0 * (ah + dh) + m * (a * a + d * d);
        let zz = zz + 2.0 * ah + m * a * a;
        let xy = xy - a * h.y;
        let xz = xz - (a * h.z + d * h.x) - m * a * d;
        let yz = yz - d * h.y;
        Inertia {
            mass: m,
            h: h + Vector3::new(a, 0.0, d) * m,
            i_o: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }
}

/// The time derivative of one body's spatial inertia (base frame) while it moves with twist `v`:
/// `dI/dt = (v x*) I - I (v x)`, in the same three-parameter form (zero mass rate).
///
/// Speed: the rotational part `[w]x ic - ic [w]x` is `S + S^T` with `S = [w]x ic` (`ic` is
/// symmetric), three cross products instead of two 3x3 products: Coriolis matrix 9327 -> 8660
/// instructions per call.
#[inline]
pub fn inertia_rate(m: f64, c: &Vector3<f64>, ic: &Matrix3<f64>, v: &Motion) -> Inertia {
    let w = &v.ang;
    let c_dot = v.point_velocity(c);
    let cd_c = c_dot.dot(c);
    let s = Matrix3::from_columns(&[
        w.cross(&ic.column(0)),
        w.cross(&ic.column(1)),
        w.cross(&ic.column(2)),
    ]);
    let ic_dot = s + s.transpose();
    let pa_dot =
        Matrix3::from_diagonal_element(2.0 * cd_c) - c_dot * c.transpose() - c * c_dot.transpose();
    Inertia {
        mass: 0.0,
        h: c_dot * m,
        i_o: ic_dot + pa_dot * m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_rate_matches_operator_form() {
        let m = 2.5;
        let c = Vector3::new(0.3, -0.1, 0.7);
        let ic = Matrix3::new(0.2, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.25);
        let v = Motion {
            ang: Vector3::new(0.4, -1.0, 0.3),
            lin: Vector3::new(0.1, 0.2, -0.5),
        };
        let u = Motion {
            ang: Vector3::new(-0.2, 0.5, 0.9),
            lin: Vector3::new(0.7, -0.3, 0.2),
        };
        let body = Inertia::from_body(m, &c, &ic);
        let expect = v.cross_force(&body.apply(&u));
        let expect = Force {
            ang: expect.ang - body.apply(&v.cross(&u)).ang,
            lin: expect.lin - body.apply(&v.cross(&u)).lin,
        };
        let got = inertia_rate(m, &c, &ic, &v).apply(&u);
        assert!((got.ang - expect.ang).norm() < 1e-14 && (got.lin - expect.lin).norm() < 1e-14);
    }

    /// Every twist, quarter turns and a general angle: the coordinate changes equal the
    /// explicit `R = Rx(alpha) Rz(theta)`, `p = (a, 0, d)` ones, and the inertia carried to the
    /// parent is `X^T I X`.
    #[test]
    fn joint_step_equals_the_explicit_transforms() {
        let (s, c) = (0.6_f64.sin(), 0.6_f64.cos());
        for (sa, ca) in [
            (0.0, 1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.3_f64.sin(), 0.3_f64.cos()),
        ] {
            let step = JointStep {
                a: -0.61,
                d: 0.17,
                twist: Twist::new(sa, ca),
                s,
                c,
            };
            let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
            let rz = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
            let (r, p) = (rx * rz, Vector3::new(-0.61, 0.0, 0.17));
            let m = Motion {
                ang: Vector3::new(0.4, -1.0, 0.3),
                lin: Vector3::new(0.1, 0.2, -0.5),
            };
            let child = step.motion_to_child(&m);
            let want = Motion {
                ang: r.transpose() * m.ang,
                lin: r.transpose() * (m.lin + m.ang.cross(&p)),
            };
            assert!((child.ang - want.ang).norm() < 1e-15);
            assert!((child.lin - want.lin).norm() < 1e-15);
            let f = Force {
                ang: Vector3::new(-0.2, 0.5, 0.9),
                lin: Vector3::new(0.7, -0.3, 0.2),
            };
            let parent = step.force_to_parent(&f);
            assert!((parent.lin - r * f.lin).norm() < 1e-15);
            assert!((parent.ang - (r * f.ang + p.cross(&(r * f.lin)))).norm() < 1e-15);
            let ic = Matrix3::new(0.2, 0.01, -0.02, 0.01, 0.3, 0.03, -0.02, 0.03, 0.25);
            let body = Inertia::from_body(2.5, &Vector3::new(0.3, -0.1, 0.7), &ic);
            let carried = step.inertia_to_parent(&body);
            let got = carried.apply(&m);
            let want = step.force_to_parent(&body.apply(&step.motion_to_child(&m)));
            assert!((got.ang - want.ang).norm() < 1e-14 && (got.lin - want.lin).norm() < 1e-14);
            assert_eq!(carried.i_o, carried.i_o.transpose());
        }
    }
}
