# Runs `fdphong-bench --quick --backend egl --out OUT` and checks its outputs:
#   bench.csv: a header with every expected column, one row per run, every family present;
#   bench.json: renderer, backend, machine, commit and a runs array as long as the CSV;
#   the PNG of every run exists;
#   the lean peers (phong-lean, gouraud-lean) ran in every view and their images match fdphong's
#   Phong and Gouraud within 1/255 (below: why that bound);
#   --level-oracle-patches with an unknown label, or without --level-oracle, is an error.
# Called by ctest as cmake -DBENCH=... -DOUT=... -P check_quick.cmake.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BENCH} --quick --backend egl --out ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fdphong-bench --quick failed (${rc}):\n${err}")
endif()

file(STRINGS ${OUT}/bench.csv lines)
list(LENGTH lines count)
math(EXPR rows "${count} - 1")
if(rows LESS 25)
  message(FATAL_ERROR "bench.csv has ${rows} rows; the quick sweep makes 25")
endif()
list(GET lines 0 header)
string(REPLACE "," ";" columns "${header}")
foreach(c view axis scene width height lights shininess method family peer mode pattern level error_target ablation
          frame_ms frames gpu_ms triangles_generated patches patches_culled patches_whole draw_calls peak_rss_mib
          psnr rmse max_error pixels_over_2 pixels_over_8 covered_pixels image reference renderer backend cpu cores
          commit counterpart counterpart_psnr counterpart_max_error counterpart_max_difference
          counterpart_pixels_differing)
  list(FIND columns ${c} at)
  if(at LESS 0)
    message(FATAL_ERROR "bench.csv lacks the column ${c}: ${header}")
  endif()
endforeach()
file(READ ${OUT}/bench.csv csv)
foreach(family phong gouraud phong-lean gouraud-lean uniform adaptive conventional ablation cpu-recursive)
  string(FIND "${csv}" ",${family}," at)
  if(at LESS 0)
    message(FATAL_ERROR "bench.csv has no run of the family ${family}")
  endif()
endforeach()
foreach(scheme dual_space culling htest recovery batching specialisation clusters)
  string(FIND "${csv}" "ablation ${scheme} " at)
  if(at LESS 0)
    message(FATAL_ERROR "bench.csv has no ablation of ${scheme}")
  endif()
endforeach()

file(READ ${OUT}/bench.json json)
foreach(key renderer backend commit)
  string(JSON value GET "${json}" ${key})
  if(value STREQUAL "")
    message(FATAL_ERROR "bench.json: ${key} is empty")
  endif()
endforeach()
string(JSON cpu GET "${json}" machine cpu)
string(JSON cores GET "${json}" machine usable_cores)
if(cores LESS 1)
  message(FATAL_ERROR "bench.json: machine.usable_cores is ${cores}")
endif()
string(JSON runs LENGTH "${json}" runs)
if(NOT runs EQUAL rows)
  message(FATAL_ERROR "bench.json has ${runs} runs, bench.csv ${rows} rows")
endif()
math(EXPR last "${runs} - 1")
# The lean peers compute the library's lighting formula with the same vertex placement (the
# precise two-step transform, so the very same pixels are covered) and differ only in float
# rounding: the order of the sums, inversesqrt for length and division, R.V expanded. That moves a
# channel by far less than one 8-bit step, so a pixel may round to the neighbouring value but
# never further: max_error (over the covered pixels) and counterpart_max_difference (RGBA over the
# whole frame, so coverage counts) are at most 1 in 0..255 units. More means a different formula,
# a different light packing or a different coverage.
set(lean_views "")
foreach(i RANGE ${last})
  string(JSON image GET "${json}" runs ${i} image)
  string(JSON psnr GET "${json}" runs ${i} psnr)
  if(NOT EXISTS ${OUT}/${image})
    message(FATAL_ERROR "run ${i}: image ${image} was not written")
  endif()
  string(JSON family GET "${json}" runs ${i} family)
  if(NOT family MATCHES "^(phong|gouraud)-lean$")
    continue()
  endif()
  string(JSON view GET "${json}" runs ${i} view)
  string(JSON counterpart GET "${json}" runs ${i} counterpart)
  string(JSON difference GET "${json}" runs ${i} counterpart_max_difference)
  string(JSON max_error GET "${json}" runs ${i} max_error)
  string(JSON peer GET "${json}" runs ${i} peer)
  string(REPLACE "-lean" "" library_mode "${family}")
  if(NOT peer STREQUAL "lean" OR NOT counterpart STREQUAL library_mode)
    message(FATAL_ERROR
      "${view} ${family}: peer '${peer}', compared with '${counterpart}' (want lean, ${library_mode})")
  endif()
  if(difference LESS 0 OR difference GREATER 1)
    message(FATAL_ERROR "${view} ${family}: differs from fdphong's ${library_mode} by ${difference}/255 (at most 1)")
  endif()
  if(family STREQUAL "phong-lean" AND max_error GREATER 1)
    message(FATAL_ERROR "${view} phong-lean: max error ${max_error}/255 against fdphong's Phong (at most 1)")
  endif()
  list(APPEND lean_views "${view} ${family}")
endforeach()
list(LENGTH lean_views lean_runs)
if(NOT lean_runs EQUAL 4)
  message(FATAL_ERROR "the quick sweep's two views should each have phong-lean and gouraud-lean: ${lean_views}")
endif()

# --level-oracle-patches names a run the oracle prices, and needs --level-oracle: a wrong label is an
# error that lists the runs, before anything runs.
execute_process(COMMAND ${BENCH} --quick --backend egl --level-oracle --level-oracle-patches "adaptive e3"
                        --out ${OUT}/oracle RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no run is labelled \"adaptive e3\".*\"adaptive e2\"")
  message(FATAL_ERROR "--level-oracle-patches with an unknown label: exit ${rc}, ${err}")
endif()
execute_process(COMMAND ${BENCH} --quick --level-oracle-patches "adaptive e2" --out ${OUT}/oracle
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "requires --level-oracle")
  message(FATAL_ERROR "--level-oracle-patches without --level-oracle: exit ${rc}, ${err}")
endif()
message(STATUS "bench.quick: ${rows} runs on ${cpu} (${cores} cores), outputs complete")
