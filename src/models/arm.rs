//! The robot a model is built for: a type per arm of the family, carrying its parameter table
//! ([`crate::robot::family`]) and the place where each model's declaration for that arm is kept
//! (Rust has no generic statics, so every arm owns one slot per model).

use super::variables::ModelInfo;
use super::{
    circle, computed_torque, dynamics, experiment, fk, ik, inverse_dynamics, observer, ur10e,
};
use crate::robot::family::{RobotSpec, UR10E, UR16E, UR3E, UR5E};
use std::sync::OnceLock;

/// A robot of the family, as a type: the models are generic in it.
pub trait Arm: Copy + Send + Sync + std::fmt::Debug + 'static {
    /// Its parameter table.
    const SPEC: &'static RobotSpec;
    /// Its models' declarations, built on first use.
    fn declarations() -> &'static Declarations;
}

/// One slot per model.
pub struct Declarations {
    pub(super) fk: OnceLock<(ModelInfo, fk::Layout)>,
    pub(super) ik: OnceLock<(ModelInfo, ik::Layout)>,
    pub(super) inverse_dynamics: OnceLock<(ModelInfo, inverse_dynamics::Layout)>,
    pub(super) dynamics: OnceLock<(ModelInfo, dynamics::Layout)>,
    pub(super) observer: OnceLock<(ModelInfo, observer::Layout)>,
    pub(super) computed_torque: OnceLock<(ModelInfo, computed_torque::Layout)>,
    pub(super) circle: OnceLock<(ModelInfo, circle::Layout)>,
    pub(super) whole: OnceLock<(ModelInfo, ur10e::Layout)>,
    pub(super) experiment: OnceLock<(ModelInfo, experiment::Layout)>,
}

impl Declarations {
    const fn new() -> Self {
        Declarations {
            fk: OnceLock::new(),
            ik: OnceLock::new(),
            inverse_dynamics: OnceLock::new(),
            dynamics: OnceLock::new(),
            observer: OnceLock::new(),
            computed_torque: OnceLock::new(),
            circle: OnceLock::new(),
            whole: OnceLock::new(),
            experiment: OnceLock::new(),
        }
    }
}

macro_rules! arm {
    ($(#[$doc:meta])* $name:ident, $spec:expr) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct $name;
        impl Arm for $name {
            const SPEC: &'static RobotSpec = &$spec;
            fn declarations() -> &'static Declarations {
                static D: Declarations = Declarations::new();
                &D
            }
        }
    };
}

arm!(
    /// The UR3e ([`crate::robot::family::UR3E`]).
    Ur3e,
    UR3E
);
arm!(
    /// The UR5e ([`crate::robot::family::UR5E`]).
    Ur5e,
    UR5E
);
arm!(
    /// The UR10e ([`crate::robot::family::UR10E`]).
    Ur10e,
    UR10E
);
arm!(
    /// The UR16e ([`crate::robot::family::UR16E`]).
    Ur16e,
    UR16E
);

/// A text of the UR10e's declarations for this robot (every "UR10e" replaced by its name), kept
/// for the life of the process as the declarations are.
pub fn text<A: Arm>(template: &str) -> &'static str {
    Box::leak(A::SPEC.text(template).into_boxed_str())
}
