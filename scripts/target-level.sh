# Sourced by .ci/run and scripts/test.sh: the build targets x86-64-v3
# (.cargo/config.toml); on an x86-64 CPU without its instructions, fall back to
# the baseline level (byte-identical results, slower) and say so.
if [ "$(uname -m)" = x86_64 ] && [ -z "${RUSTFLAGS:-}" ] && [ -r /proc/cpuinfo ]; then
    flags=$(grep -m1 '^flags' /proc/cpuinfo)
    for f in avx avx2 bmi1 bmi2 f16c fma abm movbe xsave; do
        if ! grep -qw "$f" <<<"$flags"; then
            echo "note: this CPU lacks $f (x86-64-v3): building for baseline x86-64 (RUSTFLAGS=\"-C target-cpu=x86-64\"); results are the same, only slower" >&2
            export RUSTFLAGS="-C target-cpu=x86-64"
            break
        fi
    done
fi
