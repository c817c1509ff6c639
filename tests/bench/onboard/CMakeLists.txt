if(TARGET teleop_onboard_lib)
  teleop_add_bench(bench_onboard SOURCES bench_onboard.cpp LIBS teleop_onboard_lib)
endif()
