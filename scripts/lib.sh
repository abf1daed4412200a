# Shared by the set-up steps in setup/ (sourced, not run): install Debian packages when
# missing, or say in one line what is missing and how to get it.

# apt_install PACKAGE... : installs the packages with apt-get (root only), quietly: apt's
# and dpkg's output goes to a log file that is shown only when the install fails. No
# service a package brings is started or left enabled: a policy-rc.d that refuses every
# start is in place while apt runs (removed after, or the one already there is kept),
# and the units the packages enabled are disabled again (the tests start their own
# daemons and stop them, scripts/tests/40-slurm.sh).
apt_install() {
    if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
        echo "missing: Debian packages $*; install them (as root: apt-get install $*) and run the tests again" >&2
        return 1
    fi
    local log policy=/usr/sbin/policy-rc.d ours=""
    log=$(mktemp /tmp/dualarm-apt.XXXXXX.log)
    if [ ! -e "$policy" ]; then
        printf '#!/bin/sh\n# written by dualarm scripts/lib.sh while apt-get runs; removed after\nexit 101\n' > "$policy"
        chmod 755 "$policy"
        ours=1
    fi
    echo "installing Debian packages: $* (apt-get; its output in $log)"
    local ok=1 before
    before=$(dpkg-query -W -f='${Package}\n' 2>/dev/null | sort || true)
    if [ -z "${DUALARM_APT_UPDATED:-}" ]; then
        { apt-get update -qq >>"$log" 2>&1 || { sleep 10; apt-get update -qq >>"$log" 2>&1; }; } || ok=""
        export DUALARM_APT_UPDATED=1
    fi
    if [ -n "$ok" ]; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >>"$log" 2>&1 \
            || { sleep 10; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >>"$log" 2>&1; } \
            || ok=""
    fi
    [ -n "$ours" ] && rm -f "$policy"
    # every package this install added (the ones named and their dependencies: slurm-wlm's
    # units are in slurmd and slurmctld)
    # shellcheck disable=SC2046
    disable_units $(comm -13 <(echo "$before") <(dpkg-query -W -f='${Package}\n' 2>/dev/null | sort))
    if [ -z "$ok" ]; then
        tail -n 20 "$log" >&2
        echo "missing: Debian packages $* (apt-get failed; its log: $log)" >&2
        return 1
    fi
    rm -f "$log"
}

# disable_units PACKAGE... : every systemd unit the packages installed and enabled is
# disabled again (offline: the links in /etc/systemd/system are removed), so nothing
# starts at the next boot.
disable_units() {
    local pkg unit
    for pkg in "$@"; do
        # (a package without units is no failure: grep's status is ignored under pipefail)
        { dpkg -L "$pkg" 2>/dev/null | grep -E '^/(usr/)?lib/systemd/system/[^/]+\.(service|socket|timer)$' || true; } | while read -r unit; do
            unit=$(basename "$unit")
            if command -v deb-systemd-helper >/dev/null; then
                deb-systemd-helper disable "$unit" >/dev/null 2>&1 || true
            fi
            find /etc/systemd/system -name "$unit" -type l -delete 2>/dev/null || true
        done
    done
}
