#!/usr/bin/env bash
# Reproducible archives (docs/reproducibility.md): the same sources and toolchains give
# byte-identical `.fmu` files whichever folder the clone is in. This builds every FMU a second
# time from a copy of the sources in another folder (its own target folder, and no
# `.toolchains/`, which the build then creates itself as on a fresh clone) and compares every
# archive with the one in fmu/ byte for byte, and so every platform folder in it.
#
#   bash tests/reproducible.sh    (after `cargo run --release -- --require-all-platforms`)
#
# What the second folder builds: every FMI 2.0 archive (linux64 and win64), compared byte for
# byte, and the FMI 3.0 archives without their libraries, compared entry by entry
# (docs/reproducibility.md says why the FMI 3.0 libraries are left out of the full run: the
# same toolchains, flags and link as linux64 and win64, which it repeats; measured identical
# across folders).
# REPRO_ALL=1 (the deep tier) builds and compares every library of every archive.
# REPRO_KEEP=1 keeps the copy (its path is printed).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD

# The second folder differs from this one in length and sorts on the other side of /usr (GNU ld
# used to order the DLL's import table by the full paths of the import libraries, and mingw-w64's
# live under /usr: see docs/reproducibility.md).
if [[ "$root" < "/usr" ]]; then base=/var/tmp; else base=/tmp; fi
work=$(mktemp -d "$base/ur10e-fmu-repro.XXXXXX")
if [ "${REPRO_KEEP:-0}" = 1 ]; then
    echo "reproducible: keeping $work" >&2
else
    trap 'rm -rf "$work"' EXIT
fi
copy="$work/another-folder/ur10e_fmu"
mkdir -p "$copy"

# The working tree's sources as they are (committed or not), without anything built.
git ls-files -z --cached --others --exclude-standard |
    tar --null --ignore-failed-read -T - -cf - 2>/dev/null |
    tar -xf - -C "$copy"
[ ! -e "$copy/.toolchains" ] && [ ! -e "$copy/target" ] || {
    echo "reproducible: the copy must start without .toolchains/ and target/" >&2
    exit 1
}

start=$SECONDS
log="$work/build.log"
# --no-default-features: build-fmus needs none of the tools (calibrate's plotting crates), and
# the FMU libraries are built without them either way, so the archives are the same bytes.
skip=(--skip-platforms x86_64-linux,x86_64-windows,aarch64-linux)
[ "${REPRO_ALL:-0}" = 1 ] && skip=()
if ! (cd "$copy" && env -u CARGO_TARGET_DIR cargo run --release --quiet --no-default-features -- --require-all-platforms "${skip[@]}") \
    >"$log" 2>&1; then
    cat "$log" >&2
    echo "reproducible: the build in $copy failed" >&2
    exit 1
fi
build=$((SECONDS - start))
# A fresh clone gets its zig toolchain from the first command itself.
grep -q "build-fmus: creating .*\.toolchains" "$log" || {
    cat "$log" >&2
    echo "reproducible: the build did not create $copy/.toolchains itself" >&2
    exit 1
}

status=0
n=0
for md in modelDescription/*.xml; do # the crate's FMUs (not the container of examples/container.py)
    id=$(basename "$md" .xml)
    n=$((n + 1))
    if ! cmp -s "fmu/$id.fmu" "$copy/fmu/$id.fmu"; then
        status=1
        echo "reproducible: fmu/$id.fmu differs from the one built in $copy" >&2
        mkdir -p "$work/a/$id" "$work/b/$id"
        unzip -q -o "fmu/$id.fmu" -d "$work/a/$id"
        unzip -q -o "$copy/fmu/$id.fmu" -d "$work/b/$id"
        diff -rq "$work/a/$id" "$work/b/$id" >&2 || true
    fi
done
# The FMI 3.0 archives: byte for byte when the copy built every platform, else every entry the
# copy has, and it lacks exactly the libraries (binaries/) of the platforms it skipped.
n3=0
for md in modelDescription/fmi3/*.xml; do
    id=$(basename "$md" .xml)
    n3=$((n3 + 1))
    a="fmu/fmi3/$id.fmu" b="$copy/fmu/fmi3/$id.fmu"
    if [ "${#skip[@]}" -eq 0 ]; then
        cmp -s "$a" "$b" && continue
        status=1
        echo "reproducible: $a differs from the one built in $copy" >&2
        continue
    fi
    mkdir -p "$work/a3/$id" "$work/b3/$id"
    unzip -q -o "$a" -d "$work/a3/$id"
    unzip -q -o "$b" -d "$work/b3/$id"
    want=$( (cd "$work/a3/$id" && find . -type f | grep -v -e '^./binaries/' | sort) )
    have=$( (cd "$work/b3/$id" && find . -type f | sort) )
    if [ "$want" != "$have" ]; then
        status=1
        echo "reproducible: $b has other entries than $a without its libraries:" >&2
        diff <(echo "$want") <(echo "$have") >&2 || true
        continue
    fi
    while read -r f; do
        cmp -s "$work/a3/$id/$f" "$work/b3/$id/$f" || {
            status=1
            echo "reproducible: $id.fmu (FMI 3.0): $f differs from the one built in $copy" >&2
        }
    done <<<"$have"
done
[ "$status" -eq 0 ] || exit 1

# The copy's linux64 library is the glibc 2.17 build (the zig toolchain it created was used).
so="$copy/target/x86_64-unknown-linux-gnu/fmu/libur10e_fmu.so"
glibc=$(objdump -T "$so" | grep -o 'GLIBC_[0-9.]*' | sort -uV | tail -n 1)
case "$glibc" in
    GLIBC_2.1[0-7] | GLIBC_2.[0-9] | GLIBC_2.[0-9].*) ;;
    *)
        echo "reproducible: $so needs $glibc, more than GLIBC_2.17" >&2
        exit 1
        ;;
esac
what3="byte-identical"
[ "${#skip[@]}" -eq 0 ] || what3="identical in every entry but the libraries (their builds skipped: REPRO_ALL=1 repeats them)"
echo "reproducible: $n FMI 2.0 archives byte-identical and $n3 FMI 3.0 archives $what3 to a build in $copy (build ${build} s, zig toolchain created by the build, linux64 needs at most $glibc)"
