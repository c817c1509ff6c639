teleop_add_bench(bench_control SOURCES control_bench.cpp)
