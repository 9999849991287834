# `smp sweep --shard` and `smp sweep merge` (docs/scale-out.md): a sweep run whole and as three
# shards, one given as K/N, one as a Slurm array task and one as a Kubernetes Indexed Job's pod
# (their environment variables set here), merged in any order, must give the whole run's
# results.csv, states.dot and summary.json (but its wall-clock fields). Then what the merge
# refuses, each with exit 2 and its message: a folder that is no shard's, a missing shard, one
# given twice, one of another seed, sweep file, trial count, build or split, an incomplete one,
# rows that are not the shard's.
# Run with -DSMP=<smp> -DSWEEP=<sweep file of 6 trials> -DOUT=<folder>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
include(${CMAKE_CURRENT_LIST_DIR}/refused.cmake)

# sweep(FOLDER ARG...): smp sweep SWEEP ARG... --out OUT/FOLDER must exit 0.
function(sweep folder)
  execute_process(COMMAND ${ARGN} --out ${OUT}/${folder} --no-figures
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} exited ${rc}")
  endif()
  set(printed "${out}" PARENT_SCOPE)
endfunction()

sweep(whole ${SMP} sweep ${SWEEP} -j 2)
sweep(s1 ${SMP} sweep ${SWEEP} -j 2 --shard 1/3)
if(NOT printed MATCHES "shard 1/3 \\(--shard 1/3\\): 2 of 6 trials [^\n]*: trials 0, 3 ")
  message(FATAL_ERROR "the shard's first line does not say which trials it runs:\n${printed}")
endif()
sweep(s2 ${CMAKE_COMMAND} -E env JOB_COMPLETION_INDEX=1 SMP_SHARD_COUNT=3
      ${SMP} sweep ${SWEEP} -j 2 --shard k8s)
if(NOT printed MATCHES "shard 2/3 \\(Kubernetes completion index 1 \\(2 of 3\\)\\): 2 of 6 trials")
  message(FATAL_ERROR "JOB_COMPLETION_INDEX=1 of 3 is not shard 2/3:\n${printed}")
endif()
sweep(s3 ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1
      SLURM_ARRAY_TASK_MAX=3 SLURM_ARRAY_TASK_COUNT=3 ${SMP} sweep ${SWEEP} -j 2 --shard slurm)
if(NOT printed MATCHES "shard 3/3 \\(Slurm array task 3 \\(3 of 3\\)\\): 2 of 6 trials")
  message(FATAL_ERROR "array task 3 of 1-3 is not shard 3/3:\n${printed}")
endif()
file(READ ${OUT}/s3/shard.json manifest)
string(JSON index GET "${manifest}" shard index)
string(JSON run GET "${manifest}" trials_run)
if(NOT index EQUAL 3 OR NOT run EQUAL 2)
  message(FATAL_ERROR "s3/shard.json is not shard 3 with its 2 trials:\n${manifest}")
endif()

execute_process(COMMAND ${SMP} sweep merge ${OUT}/merged ${OUT}/s3 ${OUT}/s1 ${OUT}/s2 --no-figures
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "3 shards merged into")
  message(FATAL_ERROR "smp sweep merge exited ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DA=${OUT}/whole -DB=${OUT}/merged
                        -P ${CMAKE_CURRENT_LIST_DIR}/compare_sweep_outputs.cmake
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the merged shards are not the whole sweep")
endif()
file(READ ${OUT}/merged/summary.json summary)
string(JSON jobs GET "${summary}" jobs)
if(NOT jobs EQUAL 6)
  message(FATAL_ERROR "the merged summary's jobs is ${jobs}, not the shards' 2 + 2 + 2")
endif()

# The refusals. Shards edited by hand stand for those of another build, split or an interrupted
# run (their shard.json says so); the others ran.
refused("${OUT}/whole has no shard.json: not the output of smp sweep --shard"
        sweep merge ${OUT}/x ${OUT}/whole ${OUT}/s1)
refused("missing shard 2/3 (trials 1, 4): give every shard's output folder"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s3)
refused("shard 1/3 given twice (overlapping shards): ${OUT}/s1 and ${OUT}/s1"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s1 ${OUT}/s2 ${OUT}/s3)
refused("${OUT}/s1 is the shard ${OUT}/s1's folder: merge into another"
        sweep merge ${OUT}/s1 ${OUT}/s1 ${OUT}/s2 ${OUT}/s3)
# Another seed, another file of the same seed (copies in OUT, their skill path made absolute),
# another trial count: one shard each.
file(READ ${SWEEP} text)
get_filename_component(sweep_dir ${SWEEP} DIRECTORY)
string(REGEX REPLACE "\nskill: ([^\n]*)" "\nskill: ${sweep_dir}/\\1" moved "${text}")
string(REGEX REPLACE "\nseed: [0-9]+" "\nseed: 900" seeded "${moved}")
file(WRITE ${OUT}/seed.yaml "${seeded}")
file(WRITE ${OUT}/file.yaml "${moved}")
sweep(seed ${SMP} sweep ${OUT}/seed.yaml --shard 3/3 --quiet)
sweep(file ${SMP} sweep ${OUT}/file.yaml --shard 3/3 --quiet)
sweep(trials ${SMP} sweep ${SWEEP} --trials 2 --shard 3/3 --quiet)
refused("shards of different seeds: ${OUT}/s1 has seed 500, ${OUT}/seed has seed 900"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/seed)
refused("shards of different sweep files: ${OUT}/s1 has ${SWEEP} (sha256 "
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/file)
refused("shards of different trial counts: ${OUT}/s1 has 3 trials per grid point, ${OUT}/trials has 2"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/trials)
# edited(FOLDER FROM TO): a copy of s3 whose shard.json has TO for FROM.
function(edited folder from to)
  file(COPY ${OUT}/s3/ DESTINATION ${OUT}/${folder})
  file(READ ${OUT}/${folder}/shard.json m)
  string(REPLACE "${from}" "${to}" m "${m}")
  file(WRITE ${OUT}/${folder}/shard.json "${m}")
endfunction()
string(JSON build GET "${manifest}" build)
edited(build "\"build\": \"${build}\"" "\"build\": \"0.0.1+0123456789abcdef\"")
refused("shards of different builds: ${OUT}/s1 has smp ${build}, ${OUT}/build has smp 0.0.1+0123456789abcdef"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/build)
edited(split "\"count\": 3" "\"count\": 4")
refused("shards of different splits (overlapping shards): ${OUT}/s1 has shard 1/3, ${OUT}/split has shard 3/4"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/split)
edited(interrupted "\"trials_run\": 2" "\"trials_run\": 1")
refused("${OUT}/interrupted: shard 3/3 ran 1 of its 2 trials (interrupted): run it again"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/interrupted)
file(COPY ${OUT}/s3/ DESTINATION ${OUT}/rows)
file(COPY_FILE ${OUT}/s2/results.csv ${OUT}/rows/results.csv)
refused("${OUT}/rows/results.csv holds trials 1, 4, shard 3/3 is trials 2, 5"
        sweep merge ${OUT}/x ${OUT}/s1 ${OUT}/s2 ${OUT}/rows)
if(EXISTS ${OUT}/x)
  message(FATAL_ERROR "a refused merge wrote ${OUT}/x")
endif()
