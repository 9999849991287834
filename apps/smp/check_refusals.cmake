# What the commands refuse, each with exit 2 and its message (docs/cli.md): values that used to
# be changed silently or to run unbounded. Run with -DSMP=<smp> -DSKILL=<skill> -DSWEEP=<sweep>
# -DOUT=<folder>.
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/refused.cmake)

refused("--seed: '-1' is not a whole number from 0 to 9223372036854775807" run ${SKILL} --seed -1)
refused("--seed: '99999999999999999999999' is not a whole number" run ${SKILL} --seed 99999999999999999999999)
foreach(t -1 nan 0 inf)
  refused("--max-time: '${t}' is not a time in seconds above 0" run ${SKILL} --max-time ${t})
endforeach()
refused("--jobs: '0' is not a whole number from 1 to 1024" sweep ${SWEEP} -j 0)
refused("--jobs: '10000' is not a whole number from 1 to 1024" sweep ${SWEEP} -j 10000)
refused("--trials: '0' is not a whole number from 1 to 10000000" sweep ${SWEEP} --trials 0)
refused("--trials: '1000000000' is not a whole number from 1 to 10000000" sweep ${SWEEP} --trials 1000000000)
refused("/dev/zero: is a character device, not a trace" replay /dev/zero --out ${OUT}/x.csv)
refused("/dev/zero: is a character device, not a trace" plot /dev/zero)
refused("${OUT}: error: is a directory, not a skill file" validate ${OUT})
file(WRITE ${OUT}/escape.yaml "sweep: \"../../escaped\"\nskill: ${SKILL}\ntrials: 1\n")
refused("escape.yaml:1:8: error: sweep: '../../escaped' names the output folder" sweep ${OUT}/escape.yaml)
# --shard (docs/scale-out.md): K/N, slurm or k8s, from the environment of a job array's task or
# an Indexed Job's pod; a shard that would hold no trial (the smoke sweep has 6).
refused("--shard: '0/3' is not K/N with 1 <= K <= N (e.g. 2/4), slurm or k8s" sweep ${SWEEP} --shard 0/3)
refused("--shard: '4/3' is not K/N with 1 <= K <= N (e.g. 2/4), slurm or k8s" sweep ${SWEEP} --shard 4/3)
refused("--shard 7/7 holds no trial: the sweep has 6 trials, at most 6 shards" sweep ${SWEEP} --shard 7/7)
set(smp_alone ${SMP})
set(SMP ${CMAKE_COMMAND} -E env --unset=SLURM_ARRAY_TASK_ID --unset=JOB_COMPLETION_INDEX ${smp_alone})
refused("--shard slurm: SLURM_ARRAY_TASK_ID is not set (not a task of a Slurm job array: submit with sbatch --array=0-<N-1>)"
        sweep ${SWEEP} --shard slurm)
refused("--shard k8s: JOB_COMPLETION_INDEX is not set (not a pod of a Kubernetes Indexed Job)"
        sweep ${SWEEP} --shard k8s)
set(SMP ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_STEP=2 ${smp_alone})
refused("--shard slurm: array task 5 is not one of 4 tasks from 0 in steps of 2" sweep ${SWEEP} --shard slurm)
set(SMP ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 ${smp_alone})
refused("--shard slurm: array task 5 is not one of 3 tasks from 1 in steps of 1: give the array as one range, sbatch --array=0-<N-1>"
        sweep ${SWEEP} --shard slurm)
set(SMP ${CMAKE_COMMAND} -E env JOB_COMPLETION_INDEX=4 SMP_SHARD_COUNT=4 ${smp_alone})
refused("--shard k8s: JOB_COMPLETION_INDEX=4 is not below SMP_SHARD_COUNT=4 (set it to the Job's completions)"
        sweep ${SWEEP} --shard k8s)
set(SMP ${CMAKE_COMMAND} -E env JOB_COMPLETION_INDEX=x SMP_SHARD_COUNT=4 ${smp_alone})
refused("--shard k8s: JOB_COMPLETION_INDEX='x' is not a whole number" sweep ${SWEEP} --shard k8s)
set(SMP ${smp_alone})
# An MJCF part's NaN is refused where it is written (MuJoCo 2.2 compiled it: a NaN size was
# reported as "geom #5 ... reaches nan m", a NaN inertial position as "has no mass").
set(worlds ${CMAKE_CURRENT_LIST_DIR}/../../worlds)
file(READ ${worlds}/parts/hex_peg.xml hex)
string(REPLACE "size=\"0.001\" pos=\"0.005 0 0.018\"" "size=\"nan\" pos=\"0.005 0 0.018\"" hex "${hex}")
file(WRITE ${OUT}/nan_part.xml "${hex}")
refused("mjcf.file: ${OUT}/nan_part.xml:47:47: <geom size=\"nan\">: 'nan' is not a finite number"
        validate ${worlds}/hex_peg.yaml --set mjcf.file=${OUT}/nan_part.xml)
