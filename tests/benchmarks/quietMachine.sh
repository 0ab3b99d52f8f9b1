#!/bin/bash
# Issue 11, the levers of branch perf11b, before and after side by side on a quiet machine (about 8
# minutes, up to 5 GB of memory for the 1e6-particle 3D solvers). Run from the after tree's root:
#   tests/benchmarks/quietMachine.sh [BEFORE_BUILD] [AFTER_BUILD]   (defaults /work/main/build, ./build)
# Prints the load average, then Google Benchmark's console tables (wall-clock medians of 3 repetitions);
# the tables of tests/benchmarks/README.md ("Quiet machine, issue 11 levers") are filled from them.
set -u
before="${1:-/work/main/build}/tests/benchmarks/sphBenchmarks"
after="${2:-build}/tests/benchmarks/sphBenchmarks"
for b in "$before" "$after"; do [ -x "$b" ] || { echo "quietMachine.sh: no $b (build it first)" >&2; exit 1; }; done
reps=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_min_time=0.3)
section() { echo; echo "=== $* (load average $(cut -d' ' -f1-3 /proc/loadavg))"; }

# 1. The neighbour build with cells of half the radius, rows cut to the sphere (results bit-identical):
#    RHS with a list build in every evaluation, 2D and 3D, 1 and 2 threads (the 2D 2-thread speedup of
#    deltaSPH with a build was 1.71). Before and after alternate, two rounds.
for round in 1 2; do
    for side in before after; do
        bin=$before; [ "$side" = after ] && bin=$after
        section "1. neighbour build cells, round $round, $side"
        "$bin" --benchmark_filter='^RHS/deltaSPH/N:100000/omp:[12]/real_time$|^RHS3D/deltaSPH/N:100000/omp:[12]/real_time$' "${reps[@]}"
    done
done

# 2. Scheduling: libgomp's spin-wait between the loops of one evaluation (after's binary only).
for policy in "" active passive; do
    for spin in "" 0 10000; do
        [ -n "$policy" ] && [ -n "$spin" ] && continue
        section "2. scheduling: OMP_WAIT_POLICY='$policy' GOMP_SPINCOUNT='$spin'"
        env ${policy:+OMP_WAIT_POLICY=$policy} ${spin:+GOMP_SPINCOUNT=$spin} "$after" \
            --benchmark_filter='^RHS/deltaSPH/N:100000/omp:[12]/real_time$|^RHS/deltaSPH/N:100000/omp:2/lists:kept/real_time$' "${reps[@]}"
    done
done

# 3. The particles' order in memory at 1e6 in 3D (lists kept): lattice (the generator's) against Morton.
section "3. particle order, 3D 1e6 (each solver about 1 min to set up)"
"$after" --benchmark_filter='^Order/deltaSPH/3D/N:1000000/omp:[12]/(lattice|morton)/real_time$' \
    --benchmark_repetitions=2 --benchmark_report_aggregates_only=true --benchmark_min_time=0.01

# 4. deltaALESPH's cost per particle in 3D, 1e4 and 1e6, one thread, lists kept (within 30 %?).
section "4. deltaALESPH 3D cost per particle"
"$after" --benchmark_filter='^RHS3D/deltaALESPH/N:(10000|1000000)/omp:1/lists:kept/real_time$' \
    --benchmark_repetitions=2 --benchmark_report_aggregates_only=true --benchmark_min_time=0.01
