# The include-direction check on the real tree, and on a copy of its table with a wrong-way
# include planted (the check must catch it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Layers.TreeIncludesGoTheAllowedWay
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-layers
                 --root ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.WrongWayInclude_IsCaught
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/wrong_way_test.py
                 ${PROJECT_SOURCE_DIR}/tools/check-layers ${PROJECT_SOURCE_DIR}/cmake/layers.txt)
