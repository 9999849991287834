# libFuzzer targets (clang only): configure with
#   CXX=clang++-14 cmake -S . -B build-fuzz -DSMP_BUILD_FUZZERS=ON -DSMP_SANITIZE=address
# skill_loader_fuzz: skill files; trace_reader_fuzz: traces; world_sweep_fuzz: world, sweep and
# tune files (links the simulated cell, whose library holds the world loader).
function(smp_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
smp_fuzzer(skill_loader_fuzz smp::smp)
smp_fuzzer(trace_reader_fuzz smp::smp)
smp_fuzzer(world_sweep_fuzz smp::montecarlo smp::sim smp::smp)
# tune_file_fuzz: tune files, and tune.csv and checkpoint.json as a resume reads them;
# shard_manifest_fuzz: shard.json and the sweep it records; mjcf_part_fuzz: a part's MJCF file.
smp_fuzzer(tune_file_fuzz smp::montecarlo smp::sim smp::smp)
target_compile_definitions(
  tune_file_fuzz PRIVATE SMP_FUZZ_TUNE="${PROJECT_SOURCE_DIR}/tests/tune_files/fast_peg_tune.yaml")
smp_fuzzer(shard_manifest_fuzz smp::montecarlo smp::sim smp::smp)
smp_fuzzer(mjcf_part_fuzz smp::sim smp::smp)
