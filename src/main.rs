//! `cargo run --release`: build every FMU into `fmu/` (FMI 2.0) and `fmu/fmi3/` (FMI 3.0), write each modelDescription.xml into
//! `modelDescription/` and the variable tables into `docs/interface.md` (both kept under version
//! control, so interface changes show in review). Every
//! `.fmu` carries `binaries/linux64/<id>.so` (glibc 2.17 or newer) and
//! `binaries/win64/<id>.dll` (Windows 10 or newer), built from the same sources (see
//! [`targets`]). Where a cross toolchain is missing, it says what and how to install it, and
//! still builds the rest.
//!
//! Options:
//! - `--check`: only compare the generated XML and docs/interface.md with the committed files;
//! - `--generate-only`: only write the generated XML and docs/interface.md (no library build);
//! - `--require-all-platforms`: fail instead of leaving a platform out (the test command);
//! - `--skip-platforms LIST`: leave the FMI 3.0 platforms of the comma-separated LIST
//!   (`x86_64-linux`, `x86_64-windows`, `aarch64-linux`) out of `fmu/fmi3/`, not built at all
//!   (the second folder of tests/reproducible.sh);
//! - `--panic-probe DIR`: instead of the FMUs, build test-only libraries with the `panic-probe`
//!   feature into `DIR/<platform>/` (both platforms required).

mod targets;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use targets::{Built, Options};
use ur10e_fmu::export::{archive, guid, markdown, xml, xml3};
use ur10e_fmu::models::arm::Ur10e;
use ur10e_fmu::models::{all_infos, robot_infos};

/// The libraries of every platform this machine can build; `missing` collects what was left
/// out and why (an error instead when `strict`).
fn build_libraries(
    root: &Path,
    opts_linux: &Options,
    opts_win: &Options,
    strict: bool,
    missing: &mut Vec<String>,
) -> Result<Vec<Built>, String> {
    let mut built = Vec::new();
    // Side by side (targets::two_at_a_time): each build's fat-LTO compile leaves a core idle.
    type Outcome = Result<Result<Built, String>, String>;
    let jobs: Vec<targets::Job<Outcome>> = vec![
        Box::new(|| targets::build_linux64(root, opts_linux, strict).map(Ok)),
        Box::new(|| targets::build_win64(root, opts_win)),
    ];
    for outcome in targets::two_at_a_time(jobs) {
        match outcome? {
            Ok(b) => {
                if let Some(note) = &b.note {
                    missing.push(note.clone());
                }
                built.push(b);
            }
            Err(why) if strict => return Err(why),
            Err(why) => missing.push(why),
        }
    }
    for b in &built {
        if !b.path.is_file() {
            return Err(format!("{} is missing after its build", b.path.display()));
        }
    }
    Ok(built)
}

/// The files generated from the declarations and committed: each modelDescription.xml and
/// docs/interface.md.
fn generated_files(root: &Path) -> Vec<(PathBuf, String)> {
    let infos = all_infos();
    let md_dir = root.join("modelDescription");
    let mut files: Vec<(PathBuf, String)> = infos
        .iter()
        .map(|info| {
            (
                md_dir.join(format!("{}.xml", info.identifier)),
                xml::model_description(info),
            )
        })
        .collect();
    let md3_dir = md_dir.join("fmi3");
    files.extend(infos.iter().map(|info| {
        (
            md3_dir.join(format!("{}.xml", info.identifier)),
            xml3::model_description(info),
        )
    }));
    files.push((
        root.join("docs").join("interface.md"),
        markdown::interface_md(&robot_infos::<Ur10e>()),
    ));
    files
}

/// Write the generated files, or with `check_only` only compare them with the committed ones.
fn write_generated(root: &Path, check_only: bool) -> Result<(), String> {
    let mut stale = Vec::new();
    for (path, text) in generated_files(root) {
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed != text {
            stale.push(path.display().to_string());
        }
        if !check_only {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
            std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    if check_only && !stale.is_empty() {
        return Err(format!(
            "the declarations generate other text than {}; run `cargo run --release` and review the diff",
            stale.join(", ")
        ));
    }
    if check_only {
        println!("modelDescription/ and docs/interface.md match the declarations");
    }
    Ok(())
}

fn release_profile() -> bool {
    // Build the library with the profile of this executable.
    std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(|d| d.ends_with("release")))
        .unwrap_or(true)
}

/// Each built library's platform and bytes (read before the next build may overwrite it).
fn read_libraries(built: &[Built]) -> Result<Vec<(&'static str, Vec<u8>)>, String> {
    built
        .iter()
        .map(|b| {
            let bytes = std::fs::read(&b.path).map_err(|e| format!("{}: {e}", b.path.display()))?;
            Ok((b.platform, bytes))
        })
        .collect()
}

fn build_fmus(root: &Path, strict: bool, skip: &[String]) -> Result<(), String> {
    let release = release_profile();
    let mut missing = Vec::new();
    // FMI 3.0 first: its libraries share the target folders, and the FMI 2.0 ones must be the
    // libraries left there (see targets::build_fmi3).
    build_fmi3_fmus(root, release, strict, skip, &mut missing)?;
    let linux = Options {
        release,
        features: &[],
        target_subdir: "",
    };
    let win = Options {
        release,
        features: &[],
        target_subdir: "win64",
    };
    let built = build_libraries(root, &linux, &win, strict, &mut missing)?;
    let bytes = read_libraries(&built)?;
    let binaries: Vec<archive::Binary> = bytes
        .iter()
        .map(|(platform, library)| archive::Binary { platform, library })
        .collect();
    let out = root.join("fmu");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let platforms: Vec<&str> = binaries.iter().map(|b| b.platform).collect();
    for info in all_infos() {
        let fmu = archive::fmu_bytes(info, &binaries).map_err(|e| e.to_string())?;
        let path = out.join(format!("{}.fmu", info.identifier));
        std::fs::write(&path, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
        println!(
            "wrote {} ({}; {})",
            path.display(),
            platforms.join(", "),
            guid::interface_guid(info)
        );
    }
    for m in &missing {
        eprintln!("build-fmus: warning: {m}");
    }
    Ok(())
}

/// The FMI 3.0 archives: `fmu/fmi3/<modelIdentifier>.fmu`, one per model, each with the FMI
/// 3.0 library of every platform built ([`targets::build_fmi3`]).
fn build_fmi3_fmus(
    root: &Path,
    release: bool,
    strict: bool,
    skip: &[String],
    missing: &mut Vec<String>,
) -> Result<(), String> {
    let built = targets::build_fmi3(root, release, strict, skip, missing)?;
    let bytes = read_libraries(&built)?;
    let binaries: Vec<archive::Binary> = bytes
        .iter()
        .map(|(platform, library)| archive::Binary { platform, library })
        .collect();
    let out = root.join("fmu").join("fmi3");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let platforms: Vec<&str> = binaries.iter().map(|b| b.platform).collect();
    for info in all_infos() {
        let fmu = archive::fmu3_bytes(info, &binaries).map_err(|e| e.to_string())?;
        let path = out.join(format!("{}.fmu", info.identifier));
        std::fs::write(&path, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
        println!(
            "wrote {} (FMI 3.0; {}; {})",
            path.display(),
            platforms.join(", "),
            guid::instantiation_token(info)
        );
    }
    Ok(())
}

fn build_probes(root: &Path, dir: &Path) -> Result<(), String> {
    let release = release_profile();
    // The same target folders as the FMUs' builds (the dependencies and the std of win64 are
    // shared; only this crate is rebuilt): build the probes first, then the FMUs, so the
    // libraries left in target/ are the FMUs' own.
    let linux = Options {
        release,
        features: &["panic-probe"],
        target_subdir: "",
    };
    let win = Options {
        release,
        features: &["panic-probe"],
        target_subdir: "win64",
    };
    let built = build_libraries(root, &linux, &win, true, &mut Vec::new())?;
    for b in built {
        let folder = dir.join(b.platform);
        std::fs::create_dir_all(&folder).map_err(|e| e.to_string())?;
        let name = b.path.file_name().ok_or("a library without a file name")?;
        std::fs::copy(&b.path, folder.join(name)).map_err(|e| e.to_string())?;
        println!("panic-probe library: {}", folder.join(name).display());
    }
    Ok(())
}

/// The FMI 3.0 platforms named by `--skip-platforms LIST` (none without it).
fn skip_platforms(args: &[String]) -> Result<Vec<String>, String> {
    const TUPLES: [&str; 3] = ["x86_64-linux", "x86_64-windows", "aarch64-linux"];
    let Some(i) = args.iter().position(|a| a == "--skip-platforms") else {
        return Ok(Vec::new());
    };
    let list = args
        .get(i + 1)
        .ok_or("--skip-platforms needs a comma-separated list of FMI 3.0 platforms")?;
    list.split(',')
        .map(|p| {
            if TUPLES.contains(&p) {
                Ok(p.to_string())
            } else {
                Err(format!(
                    "--skip-platforms: {p:?} is not an FMI 3.0 platform of these FMUs ({})",
                    TUPLES.join(", ")
                ))
            }
        })
        .collect()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let probe_dir = args
        .iter()
        .position(|a| a == "--panic-probe")
        .map(|i| args.get(i + 1).map(PathBuf::from));
    let result = match probe_dir {
        Some(None) => Err("--panic-probe needs a folder".to_string()),
        Some(Some(dir)) => build_probes(&root, &dir),
        None => {
            let check_only = args.iter().any(|a| a == "--check");
            let generate_only = args.iter().any(|a| a == "--generate-only");
            let strict = args.iter().any(|a| a == "--require-all-platforms");
            skip_platforms(&args).and_then(|skip| {
                write_generated(&root, check_only).and_then(|()| {
                    if check_only || generate_only {
                        Ok(())
                    } else {
                        build_fmus(&root, strict, &skip)
                    }
                })
            })
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("build-fmus: {e}");
            ExitCode::FAILURE
        }
    }
}
