# tests of the skeleton module
