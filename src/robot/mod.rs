//! Layer 1: the robot maths. Nothing here knows about FMI.
//!
//! One module per algorithm, named for what it computes. The constant model lives in
//! [`params`]; per-call quantities are plain fixed-size values on the stack.

pub mod controller;
pub mod dynamics;
pub mod family;
pub mod fk;
pub mod ik;
pub mod ik_derivatives;
pub mod jacobian;
pub mod jacobian_derivatives;
pub mod math;
pub mod observer;
pub mod params;
pub mod rotation;
pub mod rotation_derivatives;
pub mod spatial;
#[doc(hidden)]
pub mod testutil;
pub mod trajectory;
