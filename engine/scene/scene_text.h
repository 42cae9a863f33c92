// A scene file's bytes checked before toml++ reads them: outside comments and strings only
// ASCII. toml++ 3.3.0 (Debian 12's) reaches an unreachable point — undefined behaviour — on some
// non-ASCII characters where it looks for whitespace (the scene fuzzer's find, kept in
// tests/fuzz/regressions/scene); names, keys and numbers are ASCII anyway.
#pragma once

#include <string>
#include <string_view>

namespace shaker::scene {

// Throws shaker::Error at the first non-ASCII byte outside a comment or a string (its
// file:line:column).
void check_scene_text(std::string_view text, const std::string& source);

}  // namespace shaker::scene
