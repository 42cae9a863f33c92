# tests of the io module
shaker_test(io_bvh_parser_test SOURCES bvh_parser_test.cc DEPS shaker_io)
