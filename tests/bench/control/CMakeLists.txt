teleop_add_bench(bench_control SOURCES control_bench.cpp fast_hand_bench.cpp)
