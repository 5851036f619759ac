//! Layer 3: the FMI 2.0 Co-Simulation layer, written once for every model (as the Modelica
//! Reference FMUs share one `fmi2Functions.c`).
//!
//! - [`exports`]: the `fmi2*` C entry points, each behind a panic fence;
//! - [`instance`]: the state machine, value access and its checks, stepping with roll-back;
//! - [`registry`]: which model a library file serves, and the GUID check;
//! - [`logger`]: messages through the master's callback, by category;
//! - [`state`]: the serialized FMU state;
//! - [`handles`]: which component and FMU-state pointers are live, and who owns each state;
//! - [`ffi`]: the C types;
//! - [`platform`]: the one platform-specific piece (the library's own file name).

pub mod exports;
pub mod exports3;
pub mod ffi;
pub mod ffi3;
pub mod handles;
pub mod instance;
pub mod logger;
pub mod platform;
pub mod registry;
pub mod state;
