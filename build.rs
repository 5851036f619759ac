//! Build script: the link of the FMU library for each platform.
//!
//! - Linux (native or zig): a linker version script, so the `.so` exports exactly the `fmi2*`
//!   functions of the FMI 2.0 API (Co-Simulation and Model Exchange) and nothing of Rust's or its crates'
//!   (with the feature `fmi3`: exactly the `fmi3*` functions of FMI 3.0).
//! - Windows (mingw-w64): rustc's windows-gnu cdylib exports only the `#[no_mangle]` functions
//!   already; the linker is told not to stamp the build time into the PE header and to leave out
//!   the COFF symbol table, and it reads mingw-w64's import libraries through a link inside the
//!   target folder (which fixes the order of the import table: see
//!   [`mingw_import_libraries_inside_target`]), so the same sources give the same DLL bytes
//!   wherever the clone is (deterministic archives, docs/reproducibility.md).

use std::io::Write;

/// Every function of fmi2Functions.h: common, Co-Simulation and Model Exchange (each FMU serves
/// both interfaces).
const FMI2_FUNCTIONS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// Every function of fmi3Functions.h (FMI 3.0), in the header's order: the exports of the
/// library built with the feature `fmi3`.
const FMI3_FUNCTIONS: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    // The feature `fmi3` makes the FMI 3.0 library: its version script lists the fmi3 functions.
    let fmi3 = std::env::var_os("CARGO_FEATURE_FMI3").is_some();
    let exports = if fmi3 { FMI3_FUNCTIONS } else { FMI2_FUNCTIONS };
    let path = std::path::Path::new(&out).join(if fmi3 { "fmi3.version" } else { "fmi2.version" });
    let mut f = std::fs::File::create(&path).expect("write the version script");
    writeln!(f, "{{\n  global:").unwrap();
    for name in exports {
        writeln!(f, "    {name};").unwrap();
    }
    writeln!(f, "  local: *;\n}};").unwrap();
    // The list is also what the integration tests check the library's exports against.
    std::fs::write(
        std::path::Path::new(&out).join("fmi2_functions.txt"),
        FMI2_FUNCTIONS.join("\n"),
    )
    .unwrap();
    std::fs::write(
        std::path::Path::new(&out).join("fmi3_functions.txt"),
        FMI3_FUNCTIONS.join("\n"),
    )
    .unwrap();
    match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        Ok("linux") => println!(
            "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
            path.display()
        ),
        Ok("windows") if std::env::var("CARGO_CFG_TARGET_ENV").as_deref() == Ok("gnu") => {
            println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
            // No COFF symbol table: it names the import libraries rustc writes into a temporary
            // folder of a random name under the target folder, so it differed between builds.
            // The export table, which is what a master uses, is not touched.
            println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
            mingw_import_libraries_inside_target(&out);
        }
        _ => {}
    }
    println!("cargo:rerun-if-changed=build.rs");
}

/// GNU ld orders the DLL's import table by the full path of the import libraries it was given
/// (its PE script's `SORT(*)(.idata$2)`; archive members by the archive's path). Rust's std
/// brings its raw-dylib imports (`api-ms-win-core-synch-l1-2-0.dll`, `bcryptprimitives.dll`) as
/// members of `<target>/.../deps/libstd-<hash>.rlib`, mingw-w64 its import libraries from
/// `/usr/x86_64-w64-mingw32/lib` (`KERNEL32.dll`, `msvcrt.dll`, ...). So the order of the two
/// groups, and 3841 bytes of the DLL, depended on whether the clone's path sorts before or after
/// `/usr` (measured: `/tmp/...` against `/var/tmp/...`). The linker is therefore given mingw-w64's
/// folder through a link inside the target folder (`<target>/.../build/ur10e_fmu-<hash>/out/`,
/// searched before the compiler's own paths): both groups then sit below the same prefix, and
/// their order (mingw-w64's first, `build/` before `deps/`) no longer depends on the folder.
fn mingw_import_libraries_inside_target(out: &str) {
    let linker = std::env::var("RUSTC_LINKER").unwrap_or_else(|_| "x86_64-w64-mingw32-gcc".into());
    println!("cargo:rerun-if-env-changed=RUSTC_LINKER");
    let found = std::process::Command::new(&linker)
        .arg("-print-file-name=libkernel32.a")
        .output()
        .ok()
        .map(|o| std::path::PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))
        .filter(|p| p.is_absolute() && p.is_file())
        .and_then(|p| p.parent().and_then(|d| d.canonicalize().ok()));
    let Some(dir) = found else {
        println!(
            "cargo:warning=mingw-w64's libkernel32.a not found through {linker}; the DLL's \
             import order then depends on the folder of the clone"
        );
        return;
    };
    let link = std::path::Path::new(out).join("mingw-w64-lib");
    let _ = std::fs::remove_file(&link);
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&dir, &link).expect("link mingw-w64's library folder");
        println!("cargo:rustc-link-search=native={}", link.display());
    }
    #[cfg(not(unix))]
    println!(
        "cargo:warning=no symbolic link to {} on this host; the DLL's import order then \
         depends on the folder of the clone",
        dir.display()
    );
}
