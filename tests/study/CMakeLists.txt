# tools/study's statistics: defined answers on hand-made data and bad input (gtest), and the
# same figures as statsmodels' AnovaRM and MixedLM and scipy on seeded data (Debian's
# python3, where those packages are installed).
if(NOT TARGET teleop_study_stats)
  return()
endif()
teleop_add_test(test_study SOURCES stats_test.cpp LIBS teleop_study_stats)

add_executable(study_stats_probe stats_probe.cpp)
target_link_libraries(study_stats_probe PRIVATE teleop_study_stats teleop_warnings)
# Debian's interpreter, not one earlier on PATH: the referees are Debian's packages.
find_program(TELEOP_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Study.StatisticsMatchStatsmodelsAndScipy
         COMMAND ${TELEOP_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stats_reference_test.py
                 $<TARGET_FILE:study_stats_probe>)
