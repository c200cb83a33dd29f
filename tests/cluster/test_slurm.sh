#!/usr/bin/env bash
# docs/cluster.md on a real one-node Slurm: a 3-task array job of `lpg-cli ensemble --shard K/3`,
# then `lpg-cli merge`, compared byte for byte with the unsharded run.
#
# Usage: test_slurm.sh LPG_CLI DATA_DIR
#
# Installs slurm-wlm and munge (Debian) if slurmctld or munged is missing. munged, slurmctld and
# slurmd run from a temporary folder (own key, socket, slurm.conf, spool, state, logs, free ports)
# and are stopped by their pids on exit; the system's services are never used.
# Exit 0: passed with Slurm. Exit 77 (skipped): Slurm could not be installed or could not run here
# (the reason is printed); the shard/merge equality is then still checked without Slurm, and a
# failure of that is exit 1. Exit 1: LPG's output is wrong.
set -euo pipefail

if [ $# -ne 2 ]; then
    echo "usage: $0 LPG_CLI DATA_DIR" >&2
    exit 2
fi
cli=$(realpath "$1")
export LPG_DATA_DIR
LPG_DATA_DIR=$(realpath "$2")
[ -x "$cli" ] || { echo "error: $cli is not executable" >&2; exit 1; }

plan=material_handler_cycle
variants=30
seed=5
shards=3

# --- Temporary folder, cleanup -------------------------------------------------------------------
work=$(mktemp -d "${TMPDIR:-/tmp}/lpg-slurm.XXXXXX")
chmod 700 "$work"
pids=() # started daemons, in start order
running() { # running PID: the process exists and is not a zombie
    local state
    state=$(ps -o stat= -p "$1" 2>/dev/null) || return 1
    [[ $state != Z* ]]
}
stop_daemons() {
    local i pid n
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do # slurmd, slurmctld, munged
        pid=${pids[i]}
        if running "$pid"; then
            kill "$pid" 2>/dev/null || true
            for ((n = 0; n < 100; n++)); do # up to 10 s
                running "$pid" || break
                sleep 0.1
            done
            running "$pid" && kill -9 "$pid" 2>/dev/null
        fi
        wait "$pid" 2>/dev/null || true
    done
    pids=()
}
policy=/usr/sbin/policy-rc.d
own_policy=0 # 1 while this script's policy-rc.d keeps apt from starting services
cleanup() {
    stop_daemons
    [ $own_policy -eq 0 ] || rm -f "$policy"
    # A job step that slurmd started may still be writing its last lines: try again once.
    rm -rf "$work" 2>/dev/null || { sleep 1; rm -rf "$work"; }
}
trap cleanup EXIT

# The same check without Slurm: three shards in a loop, merge, compare. (Called in an `if`, where
# set -e does not apply: every step returns on failure itself.)
equality_without_slurm() {
    local d="$work/noslurm" k
    mkdir -p "$d" || return 1
    for ((k = 1; k <= shards; k++)); do
        "$cli" ensemble "$plan" --variants "$variants" --seed "$seed" --shard "$k/$shards" \
            --summary "$d/part_$k.json" -q || return 1
    done
    "$cli" merge "$d"/part_*.json -o "$d/merged.json" -q || return 1
    "$cli" ensemble "$plan" --variants "$variants" --seed "$seed" --summary "$d/whole.json" -q ||
        return 1
    cmp "$d/merged.json" "$d/whole.json"
}

# skip_slurm REASON LOG...: Slurm cannot run here. Prints the reason and the logs' tails, stops the
# daemons, checks the equality without Slurm; exit 77 if that passed, else 1.
skip_slurm() {
    local reason=$1 f
    shift
    echo "SKIPPED (Slurm): $reason" >&2
    for f in "$@"; do
        if [ -s "$f" ]; then
            echo "--- tail of $f:" >&2
            tail -n 15 "$f" >&2
        fi
    done
    stop_daemons
    echo "checking the shard/merge equality without Slurm instead"
    if equality_without_slurm; then
        echo "shard/merge equality without Slurm: passed; the Slurm part was skipped" >&2
        exit 77
    fi
    echo "FAILED: the merged shards differ from the unsharded run (without Slurm)" >&2
    exit 1
}

# --- Installation ------------------------------------------------------------------------------
sbin_path() { PATH="$PATH:/usr/sbin:/sbin" command -v "$1" 2>/dev/null || true; }

if [ -z "$(sbin_path slurmctld)" ] || [ -z "$(sbin_path munged)" ]; then
    echo "slurmctld or munged missing: installing slurm-wlm and munge with apt-get"
    [ "$(id -u)" -eq 0 ] ||
        skip_slurm "slurm-wlm and munge are missing; apt-get needs root, this is $(id -un)"
    # The packages' maintainer scripts must not start the system's munge/slurm services.
    if [ ! -e "$policy" ]; then
        printf '#!/bin/sh\nexit 101\n' >"$policy"
        chmod 755 "$policy"
        own_policy=1
    fi
    apt_ok=1
    apt-get -o DPkg::Lock::Timeout=120 update -q >/dev/null || apt_ok=0
    if [ $apt_ok -eq 1 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 install -y -q \
            --no-install-recommends slurm-wlm munge >/dev/null || apt_ok=0
    fi
    [ $own_policy -eq 0 ] || rm -f "$policy"
    own_policy=0
    [ $apt_ok -eq 1 ] ||
        skip_slurm "apt-get could not install slurm-wlm and munge (its messages are above)"
fi
PATH="$PATH:/usr/sbin:/sbin"
for p in munged slurmctld slurmd sbatch sinfo scontrol; do
    command -v "$p" >/dev/null ||
        skip_slurm "$p is missing after the installation of slurm-wlm and munge"
done

# A TCP port nobody listens on (another run's or the system's Slurm may use 6817/6818).
free_port() {
    local p
    for _ in $(seq 50); do
        p=$((20000 + RANDOM % 30000))
        if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
            echo "$p"
            return
        fi
    done
    echo 0
}

# --- munge ----------------------------------------------------------------------------------------
user=$(id -un)
group=$(id -gn)
host=$(hostname -s)
mkdir -p "$work/munge"
chmod 700 "$work/munge"
key="$work/munge/munge.key"
if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$key" --bits=1024 2>/dev/null || true
fi
[ -s "$key" ] || dd if=/dev/urandom of="$key" bs=1 count=1024 status=none
chown "$user:$group" "$key"
chmod 400 "$key"
socket="$work/munge/munge.socket"
munge_log="$work/munge/munged.log"
munged --foreground --force --socket="$socket" --key-file="$key" \
    --pid-file="$work/munge/munged.pid" --log-file="$munge_log" \
    --seed-file="$work/munge/munged.seed" >"$work/munge/munged.out" 2>&1 &
pids+=($!)
for ((n = 0; n < 100; n++)); do
    [ -S "$socket" ] && break
    kill -0 "${pids[0]}" 2>/dev/null || break
    sleep 0.1
done
if [ ! -S "$socket" ]; then
    skip_slurm "munged did not start (no socket $socket: it exited, or 10 s passed)" \
        "$munge_log" "$work/munge/munged.out"
fi
if ! munge --socket="$socket" -n </dev/null | unmunge --socket="$socket" >/dev/null 2>&1; then
    skip_slurm "munged runs but a credential does not decode (munge -n | unmunge)" "$munge_log" \
        "$work/munge/munged.out"
fi

# --- slurm.conf -----------------------------------------------------------------------------------
s="$work/slurm"
mkdir -p "$s/state" "$s/spool" "$s/jobs"
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
export SLURM_CONF="$s/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=lpgtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SwitchType=switch/none
ReturnToService=2
SlurmdParameters=config_overrides
StateSaveLocation=$s/state
SlurmdSpoolDir=$s/spool/%n
SlurmctldPidFile=$s/slurmctld.pid
SlurmdPidFile=$s/slurmd.pid
SlurmctldLogFile=$s/slurmctld.log
SlurmdLogFile=$s/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
PlugStackConfig=$s/plugstack.conf
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=lpg Nodes=$host Default=YES MaxTime=10 State=UP
EOF
: >"$s/plugstack.conf"
mkdir -p "$s/spool/$host"

# --- slurmctld, slurmd ----------------------------------------------------------------------------
slurmctld -D -i -f "$SLURM_CONF" >"$s/slurmctld.out" 2>&1 &
pids+=($!)
ctld_pid=$!
slurmd -D -N "$host" -f "$SLURM_CONF" >"$s/slurmd.out" 2>&1 &
pids+=($!)
slurmd_pid=$!
# With -D the daemons log everything to stderr too (also what comes before their log file opens).
logs=("$s/slurmctld.out" "$s/slurmd.out")

state=""
for ((n = 0; n < 120; n++)); do # up to 60 s
    kill -0 "$ctld_pid" 2>/dev/null || skip_slurm "slurmctld exited during start-up" "${logs[@]}"
    kill -0 "$slurmd_pid" 2>/dev/null ||
        skip_slurm "slurmd exited during start-up" "$s/slurmd.out" "$s/slurmctld.out"
    state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.5
done
[ "$state" = idle ] ||
    skip_slurm "node $host is not idle after 60 s (sinfo state: '${state:-no answer}')" "${logs[@]}"
scontrol ping
sinfo

# --- The array job --------------------------------------------------------------------------------
out="$work/out"
mkdir -p "$out"
cat >"$s/jobs/shard.sh" <<EOF
#!/bin/bash
#SBATCH --job-name=lpg-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=2
#SBATCH --output=$out/slurm_%A_%a.out
set -u
"$cli" ensemble $plan --variants $variants --seed $seed --shard \${SLURM_ARRAY_TASK_ID}/$shards \\
    --threads \${SLURM_CPUS_PER_TASK:-1} --summary part_\${SLURM_ARRAY_TASK_ID}.json -q
rc=\$?
echo \$rc >rc_\${SLURM_ARRAY_TASK_ID}
exit \$rc
EOF
chmod 755 "$s/jobs/shard.sh"

sbatch_rc=0
(cd "$out" && timeout 90 sbatch --array=1-$shards --chdir="$out" --wait "$s/jobs/shard.sh") ||
    sbatch_rc=$?
echo "sbatch --wait: exit $sbatch_rc"

# The job ran if every task wrote its exit status; a non-zero one is LPG's failure.
ran=1
for ((k = 1; k <= shards; k++)); do
    [ -f "$out/rc_$k" ] || ran=0
done
if [ $ran -eq 0 ]; then
    scontrol show job 2>/dev/null | grep -E "JobId|JobState|Reason|ExitCode" >&2 || true
    skip_slurm "the array job's tasks did not run (sbatch exit $sbatch_rc)" "${logs[@]}" \
        "$out"/slurm_*.out
fi
for ((k = 1; k <= shards; k++)); do
    if [ "$(cat "$out/rc_$k")" != 0 ]; then
        echo "FAILED: shard $k/$shards: lpg-cli exit $(cat "$out/rc_$k")" >&2
        cat "$out"/slurm_*_"$k".out >&2 || true
        exit 1
    fi
done
[ "$sbatch_rc" -eq 0 ] || { echo "FAILED: sbatch --wait exit $sbatch_rc" >&2; exit 1; }

"$cli" merge "$out"/part_*.json -o "$out/merged.json" -q
"$cli" ensemble "$plan" --variants "$variants" --seed "$seed" --summary "$out/whole.json" -q
if ! cmp "$out/merged.json" "$out/whole.json"; then
    echo "FAILED: the merged Slurm shards differ from the unsharded run" >&2
    exit 1
fi
echo "passed: $shards Slurm array tasks, merged, equal to the unsharded run byte for byte"
