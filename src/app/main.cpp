// SPDX-License-Identifier: MIT
// The softgl command: all of it lives in app/cli.cpp so tests can run it in-process.
#include <iostream>

#include "app/cli.h"

int main(int argc, char** argv) { return sgl::runCli(argc, argv, std::cout, std::cerr); }
