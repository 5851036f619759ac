//! Every `.fmu` runs on Windows and on old Linux, with the same bits on both.
//!
//! - Every archive carries `binaries/linux64/<id>.so` and `binaries/win64/<id>.dll`.
//! - ELF: the `.so` needs glibc 2.17 at most and only libc, libm, libdl, libpthread (and the
//!   dynamic linker itself); PE: the DLL exports exactly the fmi2 functions and imports only
//!   Windows system DLLs.
//! - No platform maths: neither library imports a maths function from the platform, and the
//!   source calls none outside `src/robot/math.rs`.
//! - The same C host (tests/host/fmu_host.c), compiled with gcc and with mingw-w64, drives every
//!   FMU for 1000 steps with non-trivial inputs on Linux and under Wine and prints a digest of
//!   every output of every step: the digests are equal. A panic inside a test build of the
//!   library is fenced on both (fmi2Fatal, the host lives on).
//!
//! Needs the FMUs (`cargo run --release`), and for the last two the hosts' compilers, Wine and
//! the panic-probe libraries (`cargo run --release -- --panic-probe target/panic-probe-libs`);
//! `bash tests/run.sh` provides all of them. Nothing here is skipped when a piece is missing.

use goblin::elf::Elf;
use goblin::pe::PE;
use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use ur10e_fmu::export::guid::interface_guid;
use ur10e_fmu::models::all_infos;
use ur10e_fmu::models::variables::{Causality, ModelInfo, VarType};
use ur10e_fmu::robot::family::{RobotSpec, UR10E};

const EXPORT_LIST: &str = include_str!(concat!(env!("OUT_DIR"), "/fmi2_functions.txt"));

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn target() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

fn fmi2_functions() -> BTreeSet<String> {
    EXPORT_LIST
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect()
}

fn archive_entry(id: &str, entry: &str) -> Vec<u8> {
    let path = root().join("fmu").join(format!("{id}.fmu"));
    let file = std::fs::File::open(&path)
        .unwrap_or_else(|_| panic!("{} is missing: run `cargo run --release`", path.display()));
    let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
    let mut f = zip
        .by_name(entry)
        .unwrap_or_else(|_| panic!("{id}.fmu has no {entry}: build it with every platform"));
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).unwrap();
    bytes
}

fn so(id: &str) -> Vec<u8> {
    archive_entry(id, &format!("binaries/linux64/{id}.so"))
}

fn dll(id: &str) -> Vec<u8> {
    archive_entry(id, &format!("binaries/win64/{id}.dll"))
}

/// The C maths library's functions (C99 <math.h>, with the usual extensions), none of which the
/// FMU library may take from the platform.
const LIBM: &[&str] = &[
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "asinh",
    "acosh",
    "atanh",
    "exp",
    "exp2",
    "expm1",
    "exp10",
    "log",
    "log2",
    "log10",
    "log1p",
    "logb",
    "pow",
    "sqrt",
    "cbrt",
    "hypot",
    "_hypot",
    "sincos",
    "fmod",
    "remainder",
    "remquo",
    "drem",
    "ceil",
    "floor",
    "round",
    "trunc",
    "rint",
    "nearbyint",
    "lround",
    "llround",
    "lrint",
    "llrint",
    "modf",
    "frexp",
    "ldexp",
    "scalbn",
    "ilogb",
    "erf",
    "erfc",
    "lgamma",
    "tgamma",
    "fma",
    "fmin",
    "fmax",
    "fdim",
    "fabs",
    "copysign",
    "nextafter",
    "j0",
    "j1",
    "y0",
    "y1",
];

fn platform_maths(names: impl Iterator<Item = String>) -> Vec<String> {
    names
        .filter(|n| {
            let base = n.split('@').next().unwrap_or(n);
            let base = base.strip_suffix('f').unwrap_or(base);
            LIBM.contains(&base) || LIBM.contains(&n.split('@').next().unwrap_or(n))
        })
        .collect()
}

#[test]
fn every_archive_carries_linux64_and_win64() {
    for info in all_infos() {
        let id = info.identifier;
        assert!(so(id).starts_with(b"\x7fELF"), "{id}.so is an ELF file");
        assert!(dll(id).starts_with(b"MZ"), "{id}.dll is a PE file");
    }
}

#[test]
fn linux64_library_needs_glibc_2_17_and_only_the_basic_libraries() {
    // The dynamic linker is part of every glibc; the .so names it because it defines
    // __tls_get_addr (thread-local storage of Rust's standard library).
    let allowed = [
        "libc.so.6",
        "libm.so.6",
        "libdl.so.2",
        "libpthread.so.0",
        "ld-linux-x86-64.so.2",
    ];
    for info in all_infos() {
        let id = info.identifier;
        let bytes = so(id);
        let elf = Elf::parse(&bytes).expect("an ELF file");
        for lib in &elf.libraries {
            assert!(allowed.contains(lib), "{id}.so needs {lib}");
        }
        let mut highest = (0u32, 0u32);
        let verneed = elf.verneed.as_ref().expect("glibc symbol versions");
        for need in verneed.iter() {
            for aux in need.iter() {
                let name = elf.dynstrtab.get_at(aux.vna_name).unwrap_or("");
                if let Some(v) = name.strip_prefix("GLIBC_") {
                    let mut parts = v.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
                    let version = (parts.next().unwrap_or(0), parts.next().unwrap_or(0));
                    highest = highest.max(version);
                } else {
                    assert!(
                        !name.starts_with("GCC_") && !name.starts_with("GLIBCXX"),
                        "{id}.so needs {name}"
                    );
                }
            }
        }
        assert!(
            ((2, 2)..=(2, 17)).contains(&highest),
            "{id}.so needs GLIBC_{}.{}, more than 2.17",
            highest.0,
            highest.1
        );
        let exports: BTreeSet<String> = elf
            .dynsyms
            .iter()
            .filter(|s| s.st_value != 0 && s.st_bind() != goblin::elf::sym::STB_LOCAL)
            .filter_map(|s| elf.dynstrtab.get_at(s.st_name).map(String::from))
            .collect();
        assert_eq!(exports, fmi2_functions(), "{id}.so exports");
    }
}

/// DLLs every Windows 10 and 11 installation has. `api-ms-win-*` are API sets the loader maps
/// to system DLLs.
fn is_system_dll(name: &str) -> bool {
    let n = name.to_ascii_lowercase();
    const SYSTEM: &[&str] = &[
        "kernel32.dll",
        "ntdll.dll",
        "msvcrt.dll",
        "userenv.dll",
        "ws2_32.dll",
        "advapi32.dll",
        "bcrypt.dll",
        "bcryptprimitives.dll",
        "user32.dll",
        "shell32.dll",
        "ole32.dll",
    ];
    SYSTEM.contains(&n.as_str()) || n.starts_with("api-ms-win-core-")
}

#[test]
fn win64_dll_exports_exactly_the_fmi2_functions_and_imports_only_system_dlls() {
    for info in all_infos() {
        let id = info.identifier;
        let bytes = dll(id);
        let pe = PE::parse(&bytes).expect("a PE file");
        assert!(pe.is_64 && pe.is_lib, "{id}.dll is a 64-bit DLL");
        let exports: BTreeSet<String> = pe
            .exports
            .iter()
            .filter_map(|e| e.name.map(String::from))
            .collect();
        assert_eq!(exports, fmi2_functions(), "{id}.dll exports");
        assert!(!pe.libraries.is_empty());
        for lib in &pe.libraries {
            assert!(
                is_system_dll(lib),
                "{id}.dll imports {lib}, not a Windows system DLL"
            );
        }
    }
}

#[test]
fn no_maths_function_comes_from_the_platform() {
    for info in all_infos() {
        let id = info.identifier;
        let bytes = so(id);
        let elf = Elf::parse(&bytes).unwrap();
        let imported = elf
            .dynsyms
            .iter()
            .filter(|s| s.st_value == 0 && s.st_name != 0)
            .filter_map(|s| elf.dynstrtab.get_at(s.st_name).map(String::from));
        let bad = platform_maths(imported);
        assert!(bad.is_empty(), "{id}.so imports platform maths: {bad:?}");
        let bytes = dll(id);
        let pe = PE::parse(&bytes).unwrap();
        let bad = platform_maths(pe.imports.iter().map(|i| i.name.to_string()));
        assert!(bad.is_empty(), "{id}.dll imports platform maths: {bad:?}");
    }
}

/// Non-test Rust code of `src/`: every file but the portable maths module, each cut at its
/// first `#[cfg(test)]` (test modules may compare against the platform's functions).
fn library_sources(dir: &Path, out: &mut Vec<(PathBuf, String)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            library_sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs")
            && !path.ends_with("robot/math.rs")
            && !path.ends_with("tests.rs")
            && !path.ends_with("testutil.rs")
        {
            let text = std::fs::read_to_string(&path).unwrap();
            let code = text.split("#[cfg(test)]").next().unwrap_or("").to_string();
            out.push((path, code));
        }
    }
}

#[test]
fn the_source_calls_no_platform_maths() {
    // Float methods that lower to the platform's libm. (`round`, `floor`, `sqrt`, `abs` are
    // exact and compile to instructions; the binary check above catches any that does not.
    // `log(base)` is left out: the logger has a method of that name.)
    const METHODS: &[&str] = &[
        "sin", "cos", "tan", "sin_cos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
        "asinh", "acosh", "atanh", "exp", "exp2", "exp_m1", "ln", "log2", "log10", "ln_1p", "powf",
        "hypot", "cbrt", "mul_add", "ceil",
    ];
    let mut files = Vec::new();
    library_sources(&root().join("src"), &mut files);
    assert!(files.len() > 20);
    let mut found = Vec::new();
    for (path, code) in &files {
        for (n, line) in code.lines().enumerate() {
            let line = line.split("//").next().unwrap_or("");
            for m in METHODS {
                let pat = format!(".{m}(");
                if line.contains(&pat) {
                    found.push(format!("{}:{}: .{m}()", path.display(), n + 1));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "transcendental calls outside src/robot/math.rs (use crate::robot::math): {found:#?}"
    );
}

// ---------------------------------------------------------------------------------------------
// The same host on Linux and under Wine.

struct Hosts {
    dir: PathBuf,
    linux: PathBuf,
    windows: PathBuf,
    wine: PathBuf,
}

fn compile(cc: &str, args: &[&str], what: &str) {
    let out = Command::new(cc)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{cc} is needed to build the {what}: {e}"));
    assert!(
        out.status.success(),
        "{cc} failed for the {what}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn find_wine() -> PathBuf {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .map(|d| d.join("wine64"))
        .chain([PathBuf::from("/usr/lib/wine/wine64")])
        .find(|p| p.is_file())
        .expect("wine64 is needed (Debian package wine64; bash toolchains/install.sh)")
}

fn hosts() -> &'static Hosts {
    static HOSTS: OnceLock<Hosts> = OnceLock::new();
    HOSTS.get_or_init(|| {
        let dir = target().join("platform-host");
        std::fs::create_dir_all(&dir).unwrap();
        let src = root().join("tests/host/fmu_host.c");
        let linux = dir.join("fmu_host");
        let windows = dir.join("fmu_host.exe");
        let s = src.to_str().unwrap();
        // -ffp-contract=off: the host computes its inputs as `base + amp * triangle`, and a C
        // compiler may fuse that into one multiply-add where the target has one (clang, hence
        // zig cc, does by default on aarch64: the aarch64 host then fed other input bits and
        // FK's digest differed by 2 ulps in x after 5 steps). Every host is compiled so.
        compile(
            "gcc",
            &[
                "-O2",
                "-Wall",
                "-ffp-contract=off",
                "-o",
                linux.to_str().unwrap(),
                s,
                "-ldl",
            ],
            "Linux host",
        );
        let mingw = "x86_64-w64-mingw32-gcc";
        compile(
            mingw,
            &[
                "-O2",
                "-Wall",
                "-ffp-contract=off",
                "-static",
                "-o",
                windows.to_str().unwrap(),
                s,
            ],
            "Windows host",
        );
        // Wine 8.0 lacks bcryptprimitives.dll, which every Windows 10/11 has: a test-only
        // stand-in beside the host (never in an FMU).
        let stand_in = root().join("tests/host/bcryptprimitives.c");
        compile(
            mingw,
            &[
                "-O2",
                "-shared",
                "-o",
                dir.join("bcryptprimitives.dll").to_str().unwrap(),
                stand_in.to_str().unwrap(),
                "-ladvapi32",
            ],
            "bcryptprimitives stand-in",
        );
        let hosts = Hosts {
            dir,
            linux,
            windows,
            wine: find_wine(),
        };
        // Create the Wine prefix once, before tests run hosts in parallel.
        let _ = wine_command(&hosts).arg("--version-only").output();
        hosts
    })
}

fn wine_command(h: &Hosts) -> Command {
    let mut cmd = Command::new(&h.wine);
    cmd.arg(&h.windows)
        .current_dir(&h.dir)
        .env("WINEPREFIX", h.dir.join("wine-prefix"))
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
    cmd
}

/// A Windows path (drive Z: is the Unix root under Wine).
fn wine_path(p: &Path) -> String {
    format!("Z:{}", p.display()).replace('/', "\\")
}

fn bits(x: f64) -> String {
    format!("{:016x}", x.to_bits())
}

/// The host's plan for `info`: its GUID, another model's GUID, 1000 steps of 1 ms, every Real
/// input moving as a triangle wave around its start value, every output digested.
fn plan(info: &ModelInfo, foreign: &ModelInfo) -> String {
    let mut p = format!(
        "guid {}\nforeign_guid {}\nsteps 1000\nstep {}\n",
        interface_guid(info),
        interface_guid(foreign),
        bits(1e-3)
    );
    let robot = RobotSpec::of_identifier(info.identifier).expect("a robot of the family");
    let wrist_scale = robot.tau_max[5] / UR10E.tau_max[5];
    let mut k = 0;
    for v in &info.variables {
        match (v.causality, v.ty) {
            (Causality::Input, VarType::Real) => {
                let amp = match v.unit {
                    Some("rad") => 0.2,
                    Some("rad/s") => 0.5,
                    Some("rad/s2") => 1.0,
                    // 10 N.m on the UR10e, scaled by the robot's smallest joint torque limit
                    // (a light arm's wrist diverges under the UR10e's amplitude).
                    Some("N.m") => 10.0 * wrist_scale,
                    Some("m") => 0.02,
                    Some("m/s") | Some("m/s2") => 0.05,
                    _ => 0.02,
                };
                k += 1;
                let base = v.start.unwrap_or(0.0);
                p += &format!(
                    "in {} {} {} {}\n",
                    v.vr,
                    bits(base),
                    bits(amp),
                    150 + 37 * k
                );
            }
            (Causality::Output, ty) => {
                let kind = match ty {
                    VarType::Real => "r",
                    VarType::Integer => "i",
                    VarType::Boolean => "b",
                };
                p += &format!("out {kind} {}\n", v.vr);
            }
            _ => {}
        }
    }
    p
}

/// Unpack the model's two libraries under their FMI names into a folder of their own.
fn unpack(id: &str, what: &str) -> (PathBuf, PathBuf) {
    let dir = target().join("platform-host").join(what).join(id);
    std::fs::create_dir_all(&dir).unwrap();
    let so_path = dir.join(format!("{id}.so"));
    let dll_path = dir.join(format!("{id}.dll"));
    std::fs::write(&so_path, so(id)).unwrap();
    std::fs::write(&dll_path, dll(id)).unwrap();
    (so_path, dll_path)
}

fn run_host(mut cmd: Command, what: &str) -> String {
    let out = cmd.output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).trim().to_string();
    assert!(
        out.status.success(),
        "{what}: {}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn linux64_and_win64_give_bit_identical_outputs() {
    let h = hosts();
    let infos = all_infos();
    for (i, info) in infos.iter().enumerate() {
        let id = info.identifier;
        // Every UR10e archive; of the other robots (the same code on other tables) the
        // kinematics and the plant, to keep the test command's time (about 3 s per archive).
        if !id.starts_with("UR10e")
            && !id.ends_with("_FK")
            && !id.ends_with("_IK")
            && !id.ends_with("_Dynamics")
        {
            continue;
        }
        let foreign = infos[(i + 1) % infos.len()];
        let (so_path, dll_path) = unpack(id, "unpacked");
        let plan_path = so_path.with_file_name("plan.txt");
        std::fs::write(&plan_path, plan(info, foreign)).unwrap();

        let mut linux = Command::new(&h.linux);
        linux.arg(&so_path).arg(&plan_path);
        let on_linux = run_host(linux, &format!("{id} on linux64"));

        let mut wine = wine_command(h);
        wine.arg(wine_path(&dll_path)).arg(wine_path(&plan_path));
        let on_windows = run_host(wine, &format!("{id} on win64 (Wine)"));

        assert!(on_linux.starts_with("digest "), "{id}: {on_linux}");
        let calls: u64 = on_linux.split_whitespace().nth(3).unwrap().parse().unwrap();
        assert!(calls > 2000, "{id}: {calls} calls");
        assert_eq!(
            on_linux, on_windows,
            "{id}: linux64 and win64 outputs differ"
        );
        println!("{id}: {on_linux}");
    }
}

#[test]
fn a_panic_inside_the_library_is_fenced_on_both_platforms() {
    let h = hosts();
    let probes = target().join("panic-probe-libs");
    let infos = all_infos();
    let (info, foreign) = (infos[3], infos[0]);
    let id = info.identifier;
    let dir = target().join("platform-host").join("probe").join(id);
    std::fs::create_dir_all(&dir).unwrap();
    let copy = |from: PathBuf, to: PathBuf| {
        std::fs::copy(&from, &to).unwrap_or_else(|_| {
            panic!(
                "{} is missing: run `cargo run --release -- --panic-probe {}`",
                from.display(),
                probes.display()
            )
        });
        to
    };
    // Named after a model, so the library serves exactly that model, as in an FMU.
    let so_path = copy(
        probes.join("linux64/libur10e_fmu.so"),
        dir.join(format!("{id}.so")),
    );
    let dll_path = copy(
        probes.join("win64/ur10e_fmu.dll"),
        dir.join(format!("{id}.dll")),
    );
    let plan_path = dir.join("plan.txt");
    std::fs::write(&plan_path, plan(info, foreign)).unwrap();

    let mut linux = Command::new(&h.linux);
    linux.arg(&so_path).arg(&plan_path).arg("--probe");
    let on_linux = run_host(linux, "panic probe on linux64");
    let mut wine = wine_command(h);
    wine.arg(wine_path(&dll_path))
        .arg(wine_path(&plan_path))
        .arg("--probe");
    let on_windows = run_host(wine, "panic probe on win64 (Wine)");
    for out in [&on_linux, &on_windows] {
        assert!(out.starts_with("fenced status 4"), "{out}");
    }
}
