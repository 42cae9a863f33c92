// Where the shipped data (styles/, scenes/) lives, so that every command works from any
// directory: $SHAKER_DATA_DIR when set, else the source tree the executable was built from, else
// the folder above the executable's install prefix, else the current directory.
#pragma once

#include <string>

namespace shaker::app {

// The folder holding styles/ and scenes/.
std::string data_dir();
// data_dir()/styles.
std::string styles_dir();

}  // namespace shaker::app
