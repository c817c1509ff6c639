# tools/study's statistics (GSL): the paper's ANOVA, corrected pairwise tests, correlations
# and mixed regression, as a library for the study program and its tests.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
add_library(teleop_study_stats STATIC
  anova_rm.cpp
  pairwise.cpp
  correlation.cpp
  mixed_model.cpp
)
target_include_directories(teleop_study_stats SYSTEM PUBLIC ${GSL_INCLUDE_DIRS})
target_include_directories(teleop_study_stats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleop_study_stats PUBLIC PkgConfig::GSL PRIVATE teleop_warnings)
