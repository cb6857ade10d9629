// Where tovsim's data lives: the folder holding scenarios/, models/ and renders/ (the figure
// scripts). An installed program finds it beside itself, under <prefix>/share/tovsim; a program
// in a build tree uses the source tree it was built from.
#pragma once

#include <string>

namespace tov {

/// <prefix>/share/tovsim if the running program is <prefix>/bin/tovsim and that folder holds
/// scenarios/; else the source tree compiled in.
std::string dataFolder();

}  // namespace tov
