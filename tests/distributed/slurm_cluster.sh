#!/usr/bin/env bash
# A single-node Slurm cluster from Debian's packages, for the distributed tests.
#   slurm_cluster.sh start DIR   writes DIR/slurm.conf, starts munged (unless
#                                one runs), slurmctld and slurmd, waits for the
#                                node to be idle; prints `export SLURM_CONF=...`
#   slurm_cluster.sh stop DIR    stops the daemons it started, by their pid
# Root only (SlurmUser=root, no systemd needed). Exits 77 with a message when
# not root or when the packages are missing, so ctest can skip.
set -euo pipefail
action=$1 dir=$2
host=$(hostname -s)

need_root_and_packages() {
  if [[ $(id -u) -ne 0 ]]; then
    echo "slurm_cluster: skipped: starting slurmctld and slurmd needs root" >&2; exit 77
  fi
  for program in munged slurmctld slurmd sbatch; do
    if ! command -v "$program" >/dev/null && [[ ! -x /usr/sbin/$program ]]; then
      echo "slurm_cluster: skipped: $program not installed (apt-get install slurmctld slurmd slurm-client munge)" >&2
      exit 77
    fi
  done
}

write_conf() {
  mkdir -p "$dir/state" "$dir/spool"
  cat > "$dir/slurm.conf" <<CONF
ClusterName=whiskerbench
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=bench Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  need_root_and_packages
  write_conf
  export SLURM_CONF=$dir/slurm.conf
  # A munged that answers is used as it is (and left running at stop).
  if ! munge -n >/dev/null 2>&1; then
    install -d -o munge -g munge -m 0755 /run/munge
    runuser -u munge -- /usr/sbin/munged
    cp /run/munge/munged.pid "$dir/munged.pid"
  fi
  /usr/sbin/slurmctld -f "$SLURM_CONF"
  /usr/sbin/slurmd -f "$SLURM_CONF"
  for _ in $(seq 60); do
    if sinfo -h -o %T 2>/dev/null | grep -qx idle; then
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 1
  done
  echo "slurm_cluster: the node did not become idle within 60 s; logs in $dir" >&2
  stop; exit 1
}

stop() {
  for daemon in slurmd slurmctld munged; do
    if [[ -s $dir/$daemon.pid ]]; then
      pid=$(cat "$dir/$daemon.pid")
      kill "$pid" 2>/dev/null || true
      # The next cluster binds the same ports: wait until this one has let go.
      # (A process nobody reaps stays a zombie, "Z": it has let go too.)
      for _ in $(seq 50); do
        [[ $(ps -o stat= -p "$pid" 2>/dev/null) == [^Z]* ]] || break
        sleep 0.2
      done
      rm -f "$dir/$daemon.pid"
    fi
  done
}

case $action in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
