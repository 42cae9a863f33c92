# tests of the clip module
