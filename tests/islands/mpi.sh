#!/usr/bin/env bash
# The MPI transport (mpirun -np 2): the same bytes as the in-process islands; an MPI run resumed
# with mpirun equals an uninterrupted one; a wrong rank count is refused; a killed rank ends the
# job with an error within 30 s, and the run then resumes from its last complete manifest; a
# run directory another process holds is refused by mpirun run and resume.
source "$(dirname "$0")/../cli/lib.bash"
source "$(dirname "$0")/islands.bash"
# ldd's whole output is read first: `ldd | grep -q` can fail under pipefail when grep exits
# early and ldd dies of SIGPIPE.
libs=$(ldd "$GNP")
if ! command -v mpirun >/dev/null || [[ $libs != *libmpi* ]]; then
  fail "this gnp is built without MPI (-DGNP_WITH_MPI=ON) or mpirun is missing"
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi() {  # RANKS ARGS...
  local n=$1
  shift
  timeout 300 mpirun -np "$n" --oversubscribe --bind-to none "$GNP" "$@"
}

island_config 12 >cfg.json
mpi 2 run --config cfg.json --threads 2 --out mpi --quiet
"$GNP" run --config cfg.json --islands 2 --threads 1 --out local --quiet
same_islands mpi local 2
echo "mpirun -np 2 = --islands 2: identical"

mpi 2 run --config cfg.json --threads 1 --out part --quiet --generations 5
mpi 2 resume part --generations 12 --threads 2 --quiet
same_islands local part 2 --final-only
echo "mpirun resume: identical"

status=0
out=$(mpi 3 resume part --quiet 2>&1) || status=$?
[[ $status -eq 2 ]] || fail "3 ranks on a 2-island run: expected exit 2, got $status: $out"
[[ $out == *"cannot resume on 3 MPI ranks"* ]] || fail "unclear refusal: $out"
echo "wrong rank count: exit 2"

# A run directory another process holds (here flock(1) on its lock file) is refused at once by
# both commands, which name the directory; nothing is changed in it.
flock part/lock sleep 60 &
holder=$!
sleep 0.5
before=$(ls -l part/checkpoints | md5sum)
for command in "resume part" "run --config cfg.json --out part"; do
  status=0
  # shellcheck disable=SC2086
  out=$(mpi 2 $command --quiet 2>&1) || status=$?
  [[ $status -eq 2 ]] || fail "mpirun $command of a held directory: expected exit 2, got $status: $out"
  [[ $out == *"part: is in use by"* ]] || fail "mpirun $command: unclear refusal: $out"
done
[[ $(ls -l part/checkpoints | md5sum) == "$before" ]] || fail "a refused command changed part/"
kill "$holder"
wait "$holder" 2>/dev/null || true
echo "locked run directory: mpirun run and resume refused with exit 2"

island_config 60 'c["problem"] = {"id": "rastrigin", "params": {"cost_iterations": 3000}}
c["islands"]["timeout_seconds"] = 10' >slow.json
"$GNP" run --config slow.json --islands 2 --threads 1 --out ref --quiet
mpirun -np 2 --oversubscribe --bind-to none "$GNP" run --config slow.json --threads 1 --out cut --quiet 2>err.txt &
pid=$!  # mpirun itself; the ranks are its children
for _ in $(seq 1 600); do
  [[ -f cut/checkpoints/manifest-000003.json ]] && break
  sleep 0.05
done
victim=$(pgrep -P "$pid" -x gnp | tail -n 1)
[[ -n $victim ]] || fail "no rank process found under mpirun $pid"
start=$SECONDS
kill -9 "$victim"
status=0
wait "$pid" || status=$?
elapsed=$((SECONDS - start))
((status != 0)) || fail "the job succeeded although a rank was killed"
((elapsed <= 30)) || fail "the job took ${elapsed}s to end after a rank was killed"
last=$(ls cut/checkpoints | grep manifest | tail -n 1)
[[ $last != manifest-000059.json ]] || fail "the rank was killed too late to test anything"
mpi 2 resume cut --threads 1 --quiet
same_islands ref cut 2
echo "killed rank: exit $status after ${elapsed}s (last manifest $last); resumed run identical"
