//! Deterministic GUIDs: a SHA-256 digest of the interface (everything a master relies on:
//! names, value references, types, causalities, variabilities, units, starts, bounds and
//! dependencies), formatted as an RFC 9562 version-8 UUID. The same interface gives the same
//! GUID on every build; a changed interface gives a new one. Descriptions do not count.
//!
//! This module is the one owner of the GUID: it reads the declarations of layer 2 (which know
//! nothing of it); modelDescription.xml and the documentation write what it computes, and the
//! runtime's check in fmi2Instantiate asks it too ([`crate::fmi::registry::guid_of`]), so the GUID
//! an archive carries is exactly the one its library accepts.

use crate::models::variables::ModelInfo;
use sha2::{Digest, Sha256};
use std::fmt::Write;

/// Bump when the meaning of an unchanged declaration changes.
const INTERFACE_EPOCH: &str = "ur10e-fmu interface 1";

pub fn interface_text(info: &ModelInfo) -> String {
    let mut s = format!("{INTERFACE_EPOCH}\n{}\n", info.identifier);
    for v in &info.variables {
        let _ = writeln!(
            s,
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
            v.name,
            v.vr,
            v.ty,
            v.causality,
            v.variability,
            v.unit,
            v.start,
            v.min,
            v.max,
            v.depends,
            v.initial_depends
        );
    }
    let me = &info.me;
    for st in &me.states {
        let _ = writeln!(
            s,
            "state {} der {} {:?}",
            st.state, st.derivative, st.depends
        );
    }
    let _ = writeln!(
        s,
        "time events {:?} completed step {}",
        me.sample_period, me.needs_completed_integrator_step
    );
    s
}

pub fn interface_guid(info: &ModelInfo) -> String {
    uuid_of(&interface_text(info))
}

/// An RFC 9562 version-8 UUID from the SHA-256 digest of `text`.
fn uuid_of(text: &str) -> String {
    let d = Sha256::digest(text.as_bytes());
    let mut b = [0u8; 16];
    b.copy_from_slice(&d[..16]);
    b[6] = (b[6] & 0x0f) | 0x80; // version 8
    b[8] = (b[8] & 0x3f) | 0x80; // variant 10
    let h: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// The FMI 3.0 interface: the FMI 2.0 interface text, and how the FMI 3.0 writer lays it out
/// (each declared run as one variable: its name, shape and first element), under its own epoch,
/// so the token never equals an FMI 2.0 GUID.
pub fn interface_text3(info: &ModelInfo) -> String {
    let mut s = format!("fmi3\n{}", interface_text(info));
    for a in &info.arrays {
        let _ = writeln!(s, "array {} {:?} {} {}", a.name, a.shape, a.first, a.len);
    }
    s
}

/// The FMI 3.0 `instantiationToken`: the GUID rule ([`interface_guid`]'s digest and format)
/// over [`interface_text3`].
pub fn instantiation_token(info: &ModelInfo) -> String {
    uuid_of(&interface_text3(info))
}
