# tests of the io module
shaker_test(io_bvh_parser_test SOURCES bvh_parser_test.cc DEPS shaker_io)
shaker_test(io_retarget_test SOURCES retarget_test.cc DEPS shaker_io)
shaker_test(io_cmu_files_test SOURCES cmu_files_test.cc DEPS shaker_io)
