# tests of the app
