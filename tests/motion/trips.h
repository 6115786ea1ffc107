#pragma once
// A small table of trips over three days (identities a, b, c), for the animation's tests: the
// command line's (motion/animate_cli_test.cpp) and the viewer's (gl/viewer_motion_test.cpp).
namespace vol::test {

inline constexpr const char* kTrips =
    "Day,Id,X,Y,Speed,Weight\n"
    "2024-01-01,a,0.1,0.1,1,3\n"
    "2024-01-01,b,0.9,0.2,2,4\n"
    "2024-01-02,a,0.3,0.4,3,5\n"
    "2024-01-03,a,0.6,0.7,4,1\n"
    "2024-01-03,b,0.5,0.9,5,2\n"
    "2024-01-03,c,0.2,0.5,1,6\n";

}  // namespace vol::test
