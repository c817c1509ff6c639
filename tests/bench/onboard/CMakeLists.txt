if(TARGET teleop_onboard_lib)
  teleop_add_bench(bench_onboard SOURCES bench_onboard.cpp LIBS teleop_onboard_lib)
  if(NOT CMAKE_CROSSCOMPILING)
    # The operator page's TLS WebSocket round trip (libwebsockets' client as the browser).
    teleop_add_bench(bench_page SOURCES bench_page.cpp LIBS teleop_onboard_lib ${LWS_LIBRARY})
    target_include_directories(bench_page SYSTEM PRIVATE ${LWS_INCLUDE_DIR})
    target_compile_definitions(bench_page PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
