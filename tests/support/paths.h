#pragma once
// Where the tests find the checkout and the build. The paths are compiled into one generated file
// (support/paths.cpp.in), not into every test as definitions, so that a compiler cache shared by
// checkouts in other folders (CI's fresh clones) hits for every test source but that one.
#include <string>

namespace vol::test {

const std::string& sourceDir();    // the checkout
const std::string& testDataDir();  // tests/data/files
const std::string& fuzzDir();      // tests/fuzz: the fuzzers' corpus and regressions
const std::string& binaryDir();    // the build folder

}  // namespace vol::test
