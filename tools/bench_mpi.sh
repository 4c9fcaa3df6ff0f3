#!/bin/bash
# BENCHMARKS.md "MPI": fleetplay --jobs J against mpirun -np N fleetplay-mpi, whole-command wall times.
# Run from anywhere after tools/setup.sh; writes to /tmp.
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
G="gen-data --demand high --states 200"
t() { local s=$(date +%s.%N); "$@" > /dev/null 2>&1; local e=$(date +%s.%N); echo "$(echo "$e - $s" | bc)"; }
rm -f /tmp/b*.txt
echo "gen jobs1 $(t build/fleetplay $G --jobs 1 --out /tmp/b1.txt)"
echo "gen jobs2 $(t build/fleetplay $G --jobs 2 --out /tmp/b2.txt)"
echo "gen np1 $(t mpirun -np 1 build/fleetplay-mpi $G --out /tmp/b3.txt)"
echo "gen np2 $(t mpirun -np 2 build/fleetplay-mpi $G --out /tmp/b4.txt)"
echo "gen np4 $(t mpirun -np 4 --oversubscribe build/fleetplay-mpi $G --out /tmp/b5.txt)"
cmp /tmp/b1.txt /tmp/b4.txt && echo same14
# near-zero work: the farm's own cost per job (3200 states = 200 jobs of 16)
Z="gen-data --demand high --states 3200 --param rollout.samples=1 --param rollout.lookahead=1"
echo "zero jobs1 $(t build/fleetplay $Z --jobs 1 --out /tmp/z1.txt)"
echo "zero np2 $(t mpirun -np 2 build/fleetplay-mpi $Z --out /tmp/z2.txt)"
echo "zero np1 $(t mpirun -np 1 build/fleetplay-mpi $Z --out /tmp/z3.txt)"
# episodes: 40 rollout episodes, model world
E="eval --world model --policies rollout --demands high --episodes 40"
echo "eval jobs1 $(t build/fleetplay $E --jobs 1 --out /tmp/e1)"
echo "eval jobs2 $(t build/fleetplay $E --jobs 2 --out /tmp/e2)"
echo "eval np2 $(t mpirun -np 2 build/fleetplay-mpi $E --out /tmp/e3)"
echo "eval np4 $(t mpirun -np 4 --oversubscribe build/fleetplay-mpi $E --out /tmp/e4)"
# greedy episodes in SUMO: startup-dominated jobs
S="eval --world sumo --policies greedy --demands high --episodes 20"
echo "sumo jobs1 $(t build/fleetplay $S --jobs 1 --out /tmp/s1b)"
echo "sumo jobs2 $(t build/fleetplay $S --jobs 2 --out /tmp/s2b)"
echo "sumo np2 $(t mpirun -np 2 build/fleetplay-mpi $S --out /tmp/s3b)"
