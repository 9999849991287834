# `smp run --video` and `smp render`, headless (no display; CI=true): the run's run.mp4 and a
# close-up rendered again from its trace, each with one frame per 1/fps of the run's time (the
# video's frame count from ffprobe against the trace's last time); and the refusals: a bad
# --size before anything runs, a trace that is not there, a replay's trace (no ground truth).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY CI=true
                        ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet --max-time 3
                        --video --size 320x240 --fps 25
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 1 OR NOT EXISTS ${OUT}/run.mp4 OR NOT out MATCHES "run.mp4: [0-9]+ frames")
  message(FATAL_ERROR "expected run.mp4 and the failure of a 3 s run (exit 1), got exit ${rc}")
endif()

# The trace's last time (s): the first column of the last row is seq, the second t.
file(STRINGS ${OUT}/trace.csv rows REGEX "^[0-9]+,[0-9]")
list(GET rows -1 last)
string(REPLACE "," ";" last "${last}")
list(GET last 1 t_end)

# frames_of(MP4 VAR): the video's frame count, by ffprobe.
function(frames_of mp4 var)
  execute_process(COMMAND ffprobe -v error -count_frames -select_streams v:0
                          -show_entries stream=nb_read_frames -of csv=p=0 ${mp4}
                  OUTPUT_VARIABLE n OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ffprobe cannot read ${mp4}")
  endif()
  set(${var} ${n} PARENT_SCOPE)
endfunction()

# floor(t_end * fps) + 1 frames (t has 6 decimals: in micro-frames to stay in integers).
string(REPLACE "." "" t_us "${t_end}")
math(EXPR want "${t_us} * 25 / 1000000 + 1")
frames_of(${OUT}/run.mp4 got)
if(NOT got EQUAL want)
  message(FATAL_ERROR "run.mp4 has ${got} frames; ${t_end} s at 25 fps is ${want}")
endif()

execute_process(COMMAND ${SMP} render ${OUT}/trace.csv --camera closeup --out ${OUT}/close.mp4
                        --size 320x240 --fps 10 --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
math(EXPR want "${t_us} * 10 / 1000000 + 1")
frames_of(${OUT}/close.mp4 got)
if(NOT rc EQUAL 0 OR NOT got EQUAL want)
  message(FATAL_ERROR "smp render: exit ${rc}, ${got} frames where ${want} were due")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/refused.cmake)
refused("--size: '641x480' is not WxH" run ${SKILL} --out ${OUT}/odd --video
               --size 641x480)
if(EXISTS ${OUT}/odd/trace.csv)
  message(FATAL_ERROR "a bad --size was refused only after the run")
endif()
# A side past 2^32 wrapped to 640 through sscanf's %d; signs and spaces are not digits.
foreach(size 4294967936x480 640x4294967776 +640x480 "640x 480" 640x480x2)
  refused("--size: '${size}' is not WxH" render ${OUT}/trace.csv --out ${OUT}/wrapped.mp4
                 --size ${size})
endforeach()
refused("no-such.csv" render ${OUT}/no-such.csv)
execute_process(COMMAND ${SMP} replay ${OUT}/trace.csv --out ${OUT}/replay.csv --quiet
                RESULT_VARIABLE rc)
refused("a replay's trace has no ground truth" render ${OUT}/replay.csv
               --out ${OUT}/replay.mp4)
if(EXISTS ${OUT}/replay.mp4)
  message(FATAL_ERROR "a refused render left a video")
endif()
