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
