# One executable for every kinematics suite, compiled with the firmware's embedded rules.
# Optional sources (another engineer's) join when present.
set(_kinematics_tests
  srs_ik_test.cpp
  g1_ik_test.cpp
  fk_oracle_test.cpp
  dls_refine_test.cpp
  tiago_ik_test.cpp
  tiago_ik_slices_test.cpp
  tiago_ik_hard_test.cpp
  published_fk_test.cpp
  ik_input_test.cpp
  subproblem_forms_test.cpp
  out_of_reach_proof_test.cpp
  g1_ik_hard_test.cpp)
set(_present)
foreach(src ${_kinematics_tests})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    list(APPEND _present ${src})
  endif()
endforeach()
teleop_add_test(test_kinematics EMBEDDED TIMEOUT 1200 SOURCES ${_present})
