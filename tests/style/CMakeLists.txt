# tests of the style module
