//! The committed modelDescription/ files and docs/interface.md are exactly what the declarations
//! generate, so every interface change shows in review. Regenerate with `cargo run --release`.

use std::path::Path;
use ur10e_fmu::export::archive::{fmu_bytes, Binary};
use ur10e_fmu::export::guid::interface_guid;
use ur10e_fmu::export::markdown::interface_md;
use ur10e_fmu::export::xml::model_description;
use ur10e_fmu::fmi::registry;
use ur10e_fmu::models::arm::Ur10e;
use ur10e_fmu::models::{all_infos, robot_infos};

#[test]
fn committed_model_descriptions_match_the_declarations() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let mut stale = Vec::new();
    for info in all_infos() {
        let path = dir.join(format!("{}.xml", info.identifier));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed != model_description(info) {
            stale.push(path.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "generated XML differs from {stale:?}: run `cargo run --release` and review the diff"
    );
}

#[test]
fn committed_fmi3_model_descriptions_match_the_declarations() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/fmi3");
    let stale: Vec<String> = all_infos()
        .into_iter()
        .map(|info| dir.join(format!("{}.xml", info.identifier)))
        .zip(all_infos())
        .filter(|(path, info)| {
            std::fs::read_to_string(path).unwrap_or_default()
                != ur10e_fmu::export::xml3::model_description(info)
        })
        .map(|(path, _)| path.display().to_string())
        .collect();
    assert!(
        stale.is_empty(),
        "generated FMI 3.0 XML differs from {stale:?}: run `cargo run --release` and review the diff"
    );
}

#[test]
fn fmi3_tokens_are_distinct_from_each_other_and_from_the_fmi2_guids() {
    use ur10e_fmu::export::guid::instantiation_token;
    let infos = all_infos();
    let mut all: Vec<String> = infos.iter().map(|i| interface_guid(i)).collect();
    all.extend(infos.iter().map(|i| instantiation_token(i)));
    let n = all.len();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), n);
}

#[test]
fn committed_interface_page_matches_the_declarations() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/interface.md");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == interface_md(&robot_infos::<Ur10e>()),
        "the declarations generate another {}: run `cargo run --release` and review the diff",
        path.display()
    );
}

#[test]
fn guids_are_deterministic_and_distinct_and_the_runtime_checks_exports_guid() {
    let infos = all_infos();
    let guids: Vec<String> = infos.iter().map(|i| interface_guid(i)).collect();
    for (i, a) in infos.iter().enumerate() {
        assert_eq!(guids[i], interface_guid(a), "{}", a.identifier);
        // What fmi2Instantiate accepts is what the XML carries: one rule, in export.
        assert_eq!(registry::guid_of(a), guids[i], "{}", a.identifier);
        for (b, g) in infos[i + 1..].iter().zip(&guids[i + 1..]) {
            assert_ne!(&guids[i], g, "{} and {}", a.identifier, b.identifier);
        }
    }
}

#[test]
fn archives_are_byte_identical_for_the_same_sources() {
    // The archives `cargo run --release` wrote (another process, earlier) against a rebuild here
    // from the libraries its cross builds left in target/.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let read = |p: std::path::PathBuf| {
        std::fs::read(&p)
            .unwrap_or_else(|_| panic!("{} is missing: run `cargo run --release`", p.display()))
    };
    // The platforms the archives carry (win64 only where its toolchain was there: `cargo run
    // --release` without it writes linux64-only archives).
    let first = root
        .join("fmu")
        .join(format!("{}.fmu", all_infos()[0].identifier));
    let listing = zip::ZipArchive::new(std::io::Cursor::new(read(first))).unwrap();
    let has_win64 = listing
        .file_names()
        .any(|n| n.starts_with("binaries/win64/"));
    let so = read(target.join("x86_64-unknown-linux-gnu/fmu/libur10e_fmu.so"));
    let dll = if has_win64 {
        read(target.join("win64/x86_64-pc-windows-gnu/fmu/ur10e_fmu.dll"))
    } else {
        Vec::new()
    };
    // Any order of the (platform, library) pairs gives the same archive.
    let mut binaries = vec![Binary {
        platform: "linux64",
        library: &so,
    }];
    if has_win64 {
        binaries.insert(
            0,
            Binary {
                platform: "win64",
                library: &dll,
            },
        );
    }
    for info in all_infos() {
        let path = root.join("fmu").join(format!("{}.fmu", info.identifier));
        let built = read(path.clone());
        let again = fmu_bytes(info, &binaries).unwrap();
        assert!(built == again, "{} is not reproducible", path.display());
        let mut reversed = binaries.clone();
        reversed.reverse();
        assert!(again == fmu_bytes(info, &reversed).unwrap());
    }
}
