//! Part of the build command (`cargo run --release`), not of the FMU library: building the FMU
//! library for each FMI platform.
//!
//! - `linux64`: `cargo zigbuild` for `x86_64-unknown-linux-gnu.2.17` (zig links against glibc
//!   2.17's symbol versions, so the `.so` loads on RHEL 7 and newer). zig and cargo-zigbuild are
//!   two PyPI packages: when `.toolchains/` lacks them the build creates that venv itself
//!   (`python3 -m venv`, `pip install -r toolchains/requirements.txt`, said on stderr). Only
//!   when that fails (no python3-venv, no PyPI) is the library built natively, needing this
//!   machine's glibc (a warning says so and why).
//! - `win64`: Debian's Rust 1.96 (`rustc-web`, `cargo-web`) builds std for
//!   `x86_64-pc-windows-gnu` from its source (`rust-web-src`, `-Zbuild-std`) and links with
//!   mingw-w64's gcc. The DLL imports only Windows system DLLs.
//!
//! - `aarch64-linux` (FMI 3.0 archives only: FMI 2.0 names no folder for it): Debian's Rust 1.96
//!   builds std for `aarch64-unknown-linux-gnu` from its source (`-Zbuild-std`, as for win64),
//!   and `cargo zigbuild` links it against glibc 2.17's symbol versions
//!   (`aarch64-unknown-linux-gnu.2.17`), with zig's own unwinder (no libgcc_s).
//!
//! Every cross build remaps the source paths it embeds, so the same sources and toolchains give
//! the same bytes wherever the repository is cloned. What is missing is named with the one line
//! that installs it (`bash toolchains/install.sh`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The one line that installs every cross toolchain (pinned versions).
pub const INSTALL: &str = "bash toolchains/install.sh";

/// A library built for one FMI platform.
pub struct Built {
    /// The platform folder name: FMI 2.0's `linux64`, `win64`; FMI 3.0's platform tuples
    /// `x86_64-linux`, `x86_64-windows`, `aarch64-linux` ([`build_fmi3`]).
    pub platform: &'static str,
    pub path: PathBuf,
    /// Something the user should know about this build (a fallback), if any.
    pub note: Option<String>,
}

/// How to build: the profile and the features of the library.
pub struct Options<'a> {
    pub release: bool,
    pub features: &'a [&'a str],
    /// Target folder below `<target>/`; cross builds keep their own so toolchains never mix.
    pub target_subdir: &'a str,
}

fn target_root(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// The folder of the profile's artifacts: `fmu` (fat LTO, see Cargo.toml) for the libraries
/// that ship, `debug` when the build command itself runs in debug.
fn profile_dir(release: bool) -> &'static str {
    if release {
        "fmu"
    } else {
        "debug"
    }
}

/// `cargo <subcommand> --lib` for the crate at `root`, without the variables of the
/// `cargo run` that started us (they would point the inner cargo at the wrong toolchain).
fn cargo_lib(cargo: &Path, subcommand: &str, root: &Path, opts: &Options) -> Command {
    let mut cmd = Command::new(cargo);
    const OURS: [&str; 6] = [
        "CARGO_PKG_",
        "CARGO_MANIFEST_",
        "CARGO_CRATE_",
        "CARGO_BIN_",
        "CARGO_PRIMARY_PACKAGE",
        "CARGO_TARGET_DIR",
    ];
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy();
        if OURS.iter().any(|p| k.starts_with(p)) || k == "RUSTC" {
            cmd.env_remove(&*k);
        }
    }
    cmd.args([subcommand, "--lib", "--quiet", "--manifest-path"])
        .arg(root.join("Cargo.toml"));
    if opts.release {
        cmd.args(["--profile", "fmu"]);
    }
    // The FMU libraries need none of the default features (the `calibrate` tool's plots).
    cmd.arg("--no-default-features");
    if !opts.features.is_empty() {
        cmd.arg("--features").arg(opts.features.join(","));
    }
    cmd
}

/// `--remap-path-prefix` for the repository and the crate registry, so the library does not
/// carry the path it was built at.
fn remap_flags(root: &Path) -> String {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    let mut flags = vec![format!("--remap-path-prefix={}=/ur10e_fmu", root.display())];
    if let Some(h) = home {
        flags.push(format!("--remap-path-prefix={}=/cargo", h.display()));
    }
    flags.join("\x1f")
}

fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot start the {what} build: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("the {what} build failed ({status})"))
    }
}

fn find_in_path(name: &str, first: &[PathBuf]) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    first
        .iter()
        .cloned()
        .chain(std::env::split_paths(&path))
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// The venv where `toolchains/install.sh` (or the build itself, [`ensure_zig`]) puts
/// cargo-zigbuild and zig.
fn toolchain_venv(root: &Path) -> PathBuf {
    root.join(".toolchains")
}

fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The zig toolchain of the linux64 build: `.toolchains/bin/cargo-zigbuild`, created here when
/// it is missing or older than `toolchains/requirements.txt` (a Python venv and two PyPI
/// packages, no root needed; the same venv and stamp as `toolchains/install.sh`, so either one
/// finds the other's work). `Err` says why it could not be created.
fn ensure_zig(root: &Path) -> Result<PathBuf, String> {
    // Once per run: the builds run side by side ([`two_at_a_time`]), and two of them creating
    // the same venv would delete each other's; the second waits for the first's answer.
    static ZIG: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    ZIG.get_or_init(|| create_zig(root)).clone()
}

fn create_zig(root: &Path) -> Result<PathBuf, String> {
    let venv = toolchain_venv(root);
    let zigbuild = venv.join("bin").join("cargo-zigbuild");
    let req = root.join("toolchains").join("requirements.txt");
    let stamp = venv.join(".requirements.sha256");
    let want = sha256_hex(&std::fs::read(&req).map_err(|e| format!("{}: {e}", req.display()))?);
    let have = std::fs::read_to_string(&stamp).unwrap_or_default();
    if zigbuild.is_file() && have.trim() == want {
        return Ok(zigbuild);
    }
    eprintln!(
        "build-fmus: creating {} (zig and cargo-zigbuild from PyPI, pinned in {}) for the \
         glibc 2.17 build of linux64; once per clone, about 10 s",
        venv.display(),
        req.display()
    );
    let _ = std::fs::remove_dir_all(&venv);
    let python = std::env::var_os("PYTHON").unwrap_or_else(|| "python3".into());
    let ok = |cmd: &mut Command| cmd.status().map(|s| s.success()).unwrap_or(false);
    if !ok(Command::new(&python).args(["-m", "venv"]).arg(&venv)) {
        let _ = std::fs::remove_dir_all(&venv);
        return Err(format!(
            "`{} -m venv {}` failed (on Debian it needs the package python3-venv)",
            python.to_string_lossy(),
            venv.display()
        ));
    }
    if !ok(Command::new(venv.join("bin").join("python"))
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&req))
    {
        let _ = std::fs::remove_dir_all(&venv);
        return Err(format!(
            "pip could not install {} (is PyPI reachable?)",
            req.display()
        ));
    }
    std::fs::write(&stamp, format!("{want}\n")).map_err(|e| format!("{}: {e}", stamp.display()))?;
    if zigbuild.is_file() {
        Ok(zigbuild)
    } else {
        Err(format!(
            "{} is missing after the install",
            zigbuild.display()
        ))
    }
}

/// Build the linux64 library. `Err` only when even the native build fails; a zig toolchain
/// that cannot be had (neither in `.toolchains/`, created on demand, nor on PATH) gives a
/// native build with a note (or an error when `strict`).
pub fn build_linux64(root: &Path, opts: &Options, strict: bool) -> Result<Built, String> {
    let (zigbuild, why_not) = match ensure_zig(root) {
        Ok(zb) => (Some(zb), String::new()),
        Err(why) => (find_in_path("cargo-zigbuild", &[]), why),
    };
    let tools = toolchain_venv(root).join("bin");
    let rustup_cargo = PathBuf::from(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    let target = target_root(root).join(opts.target_subdir);
    let triple = "x86_64-unknown-linux-gnu";
    match zigbuild {
        Some(zb) => {
            let mut cmd = cargo_lib(&rustup_cargo, "zigbuild", root, opts);
            // cargo finds `cargo-zigbuild` (and it finds zig) on PATH: put its folder first.
            let bin_dir = zb.parent().map(Path::to_path_buf).unwrap_or(tools);
            let path = std::env::var_os("PATH").unwrap_or_default();
            let paths = std::iter::once(bin_dir).chain(std::env::split_paths(&path));
            cmd.env(
                "PATH",
                std::env::join_paths(paths).map_err(|e| e.to_string())?,
            )
            .args(["--target", &format!("{triple}.2.17")])
            .arg("--target-dir")
            .arg(&target)
            .env("CARGO_ENCODED_RUSTFLAGS", remap_flags(root));
            run(cmd, "linux64 (zig, glibc 2.17)")?;
            Ok(Built {
                platform: "linux64",
                path: target
                    .join(triple)
                    .join(profile_dir(opts.release))
                    .join("libur10e_fmu.so"),
                note: None,
            })
        }
        None if strict => Err(format!(
            "linux64: cargo-zigbuild is missing (needed for a .so that loads on glibc 2.17): \
             {why_not}; install it with: {INSTALL}"
        )),
        None => {
            let mut cmd = cargo_lib(&rustup_cargo, "build", root, opts);
            cmd.arg("--target-dir").arg(&target);
            run(cmd, "linux64 (native)")?;
            Ok(Built {
                platform: "linux64",
                path: target
                    .join(profile_dir(opts.release))
                    .join("libur10e_fmu.so"),
                note: Some(format!(
                    "linux64: cargo-zigbuild is missing ({why_not}), so the .so was linked \
                     against this machine's glibc and will not load on older systems; for the \
                     glibc 2.17 build install it with: {INSTALL}"
                )),
            })
        }
    }
}

/// A Rust compiler that can build std for another target (`-Zbuild-std`): Debian's 1.96 with
/// the std source of exactly that compiler.
struct StdToolchain {
    cargo: PathBuf,
    rustc: PathBuf,
}

/// `missing` turns what is missing into the sentence that says so.
fn std_toolchain(missing: &dyn Fn(&str) -> String) -> Result<StdToolchain, String> {
    let cargo = PathBuf::from(std::env::var("WIN64_CARGO").unwrap_or("/usr/bin/cargo".into()));
    let rustc = PathBuf::from(std::env::var("WIN64_RUSTC").unwrap_or("/usr/bin/rustc".into()));
    if !cargo.is_file() || !rustc.is_file() {
        return Err(missing("Debian's Rust 1.96 (rustc-web, cargo-web)"));
    }
    let sysroot = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .output()
        .map_err(|_| missing("a working /usr/bin/rustc"))?;
    let sysroot = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim());
    if !sysroot
        .join("lib/rustlib/src/rust/library/std/Cargo.toml")
        .is_file()
    {
        return Err(missing("the std source of that compiler (rust-web-src)"));
    }
    Ok(StdToolchain { cargo, rustc })
}

/// What the win64 build needs, or the sentence that says what is missing.
struct WinToolchain {
    cargo: PathBuf,
    rustc: PathBuf,
    linker: PathBuf,
}

fn win64_toolchain() -> Result<WinToolchain, String> {
    let missing = |what: &str| {
        format!("win64 skipped: {what} is missing; install the win64 toolchain with: {INSTALL}")
    };
    let StdToolchain { cargo, rustc } = std_toolchain(&missing)?;
    let linker = find_in_path("x86_64-w64-mingw32-gcc-posix", &[])
        .or_else(|| find_in_path("x86_64-w64-mingw32-gcc", &[]))
        .ok_or_else(|| missing("the mingw-w64 linker (gcc-mingw-w64-x86-64)"))?;
    Ok(WinToolchain {
        cargo,
        rustc,
        linker,
    })
}

/// Build the win64 DLL: `Ok(Err(why))` when the toolchain is missing, `Err` when the build
/// itself fails.
pub fn build_win64(root: &Path, opts: &Options) -> Result<Result<Built, String>, String> {
    let tc = match win64_toolchain() {
        Ok(tc) => tc,
        Err(why) => return Ok(Err(why)),
    };
    let triple = "x86_64-pc-windows-gnu";
    let target = target_root(root).join(opts.target_subdir);
    let mut cmd = cargo_lib(&tc.cargo, "build", root, opts);
    cmd.args(["--target", triple, "-Zbuild-std=std,panic_unwind"])
        .arg("--target-dir")
        .arg(&target)
        .env("RUSTC", &tc.rustc)
        // build-std is unstable; Debian's compiler is a stable release of exactly the std
        // source it ships, and the bootstrap switch is how such a compiler allows it.
        .env("RUSTC_BOOTSTRAP", "1")
        .env("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", &tc.linker)
        .env("CARGO_ENCODED_RUSTFLAGS", remap_flags(root));
    run(cmd, "win64 (mingw-w64)")?;
    Ok(Ok(Built {
        platform: "win64",
        path: target
            .join(triple)
            .join(profile_dir(opts.release))
            .join("ur10e_fmu.dll"),
        note: None,
    }))
}

/// The FMI 3.0 libraries (the crate with the feature `fmi3`: it exports exactly the fmi3
/// functions), one [`Built`] per FMI 3.0 platform tuple: `aarch64-linux` ([`build_aarch64_linux`],
/// where its toolchain is installed), `x86_64-linux` (the zig build for glibc 2.17, as linux64)
/// and `x86_64-windows` (as win64, where its toolchain is installed), built two at a time
/// ([`two_at_a_time`]; aarch64 first, the longest from cold, std included). The two x86_64 ones
/// share the FMI 2.0 builds' target folders (`<target>/`, `<target>/win64`): the dependencies and
/// win64's std are built once for both, only this crate is built again with the feature (a
/// separate folder would build every dependency and std a second time on a fresh machine); the
/// aarch64 one has `<target>/aarch64`. So the x86_64 library files are overwritten by the next
/// build: read them before building the FMI 2.0 libraries, which `cargo run --release` builds
/// after these, so the libraries left in the target folders are the FMI 2.0 ones (what the tests
/// of target/ read), and no two builds of one pair share a folder. What is left out goes into
/// `missing` (an error instead when `strict`), as for FMI 2.0; the platforms named in `skip` are
/// not built at all (the second folder of tests/reproducible.sh).
pub fn build_fmi3(
    root: &Path,
    release: bool,
    strict: bool,
    skip: &[String],
    missing: &mut Vec<String>,
) -> Result<Vec<Built>, String> {
    let linux = Options {
        release,
        features: &["fmi3"],
        target_subdir: "",
    };
    let win = Options {
        release,
        features: &["fmi3"],
        target_subdir: "win64",
    };
    let arm = Options {
        release,
        features: &["fmi3"],
        target_subdir: "aarch64",
    };
    type Outcome = Result<Result<Built, String>, String>;
    let tuple = |platform: &'static str| move |b: Built| Built { platform, ..b };
    let mut jobs: Vec<(&str, Job<Outcome>)> = vec![
        (
            "aarch64-linux",
            Box::new(|| build_aarch64_linux(root, &arm)),
        ),
        (
            "x86_64-linux",
            Box::new(|| build_linux64(root, &linux, strict).map(|b| Ok(tuple("x86_64-linux")(b)))),
        ),
        (
            "x86_64-windows",
            Box::new(|| build_win64(root, &win).map(|r| r.map(tuple("x86_64-windows")))),
        ),
    ];
    jobs.retain(|(platform, _)| !skip.iter().any(|s| s == platform));
    let mut built = Vec::new();
    for outcome in two_at_a_time(jobs.into_iter().map(|(_, job)| job).collect()) {
        match outcome? {
            Ok(lib) => {
                if let Some(note) = &lib.note {
                    missing.push(format!("FMI 3.0 {note}"));
                }
                built.push(lib);
            }
            Err(why) if strict => return Err(why),
            Err(why) => missing.push(format!("FMI 3.0 {why}")),
        }
    }
    for b in &built {
        if !b.path.is_file() {
            return Err(format!("{} is missing after its build", b.path.display()));
        }
    }
    Ok(built)
}

/// Build the aarch64-linux library (glibc 2.17) for the FMI 3.0 archives: `Ok(Err(why))` when
/// the toolchain is missing (Debian's Rust 1.96 with its std source, or zig), `Err` when the
/// build itself fails.
pub fn build_aarch64_linux(root: &Path, opts: &Options) -> Result<Result<Built, String>, String> {
    let missing = |what: &str| {
        format!(
            "aarch64-linux skipped: {what} is missing; install the aarch64 toolchain with: \
             {INSTALL}"
        )
    };
    let tc = match std_toolchain(&missing) {
        Ok(tc) => tc,
        Err(why) => return Ok(Err(why)),
    };
    let zigbuild = match ensure_zig(root) {
        Ok(zb) => zb,
        Err(why) => return Ok(Err(missing(&format!("cargo-zigbuild ({why})")))),
    };
    let triple = "aarch64-unknown-linux-gnu";
    let target = target_root(root).join(opts.target_subdir);
    let mut cmd = cargo_lib(&tc.cargo, "zigbuild", root, opts);
    // cargo finds `cargo-zigbuild` (and it finds zig) on PATH: put its folder first; it calls
    // back the cargo that started it (Debian's), which builds std with Debian's rustc.
    let bin_dir = zigbuild
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| toolchain_venv(root).join("bin"));
    let path = std::env::var_os("PATH").unwrap_or_default();
    let paths = std::iter::once(bin_dir).chain(std::env::split_paths(&path));
    cmd.env(
        "PATH",
        std::env::join_paths(paths).map_err(|e| e.to_string())?,
    )
    .args([
        "--target",
        &format!("{triple}.2.17"),
        "-Zbuild-std=std,panic_unwind",
    ])
    .arg("--target-dir")
    .arg(&target)
    .env("RUSTC", &tc.rustc)
    // As for win64: build-std is unstable, and Debian's stable compiler of exactly the std
    // source it ships allows it with the bootstrap switch.
    .env("RUSTC_BOOTSTRAP", "1")
    .env("CARGO_ENCODED_RUSTFLAGS", remap_flags(root));
    run(cmd, "aarch64-linux (zig, glibc 2.17)")?;
    Ok(Ok(Built {
        platform: "aarch64-linux",
        path: target
            .join(triple)
            .join(profile_dir(opts.release))
            .join("libur10e_fmu.so"),
        note: None,
    }))
}

/// A library build to run: a closure giving its result.
pub type Job<'a, T> = Box<dyn FnOnce() -> T + Send + 'a>;

/// Run the jobs two at a time, in their order, and give their results in that order. A cargo
/// build keeps both cores of a 2-core machine busy while it compiles the dependencies, but the
/// fat-LTO compile of the crate itself (one codegen unit) is single-threaded, and it is most of
/// a warm build: two builds side by side fill the core the other leaves idle.
pub fn two_at_a_time<T: Send>(jobs: Vec<Job<'_, T>>) -> Vec<T> {
    use std::sync::Mutex;
    let n = jobs.len();
    let queue = Mutex::new(jobs.into_iter().enumerate().collect::<Vec<_>>());
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                // The next job, in order.
                let job = {
                    let mut q = queue.lock().unwrap_or_else(|e| e.into_inner());
                    if q.is_empty() {
                        break;
                    }
                    q.remove(0)
                };
                let (i, f) = job;
                let r = f();
                results.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(r);
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}
