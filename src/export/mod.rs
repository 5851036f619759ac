//! Layer 4: export, apart from the runtime. modelDescription.xml ([`xml`]),
//! documentation/index.html ([`docs`]) and docs/interface.md ([`markdown`]) are generated from
//! the models' declarations; the `.fmu` archive ([`archive`]) packs them with the built
//! library. [`guid`] derives each model's GUID from its interface (the one rule; the FMI
//! layer's GUID check asks it too).

pub mod archive;
pub mod docs;
pub mod guid;
pub mod markdown;
pub mod units;
pub mod xml;
pub mod xml3;
