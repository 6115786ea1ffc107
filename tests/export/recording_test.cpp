// The viewer's recording (apps/viewer/recorder.h): a script's `record start FILE.mp4` ... `record stop`
// and the Run panel's Record button, headless, make a film of the 3D view, one frame per 1/30 s of
// the script's simulated clock (a GUI frame each); a bad recording command is refused before the viewer starts.
#include <gtest/gtest.h>

#include "export/export_test_util.h"
#include "support/temp_dir.h"
#include "vol/export/picture_format.h"

namespace vol {
namespace {

using test::TempDir;

#ifdef VOL_TEST_HAVE_VIEWER

test::CliResult view(const TempDir& dir, const std::string& script) {
    return test::runCli({"view", "--headless", "--renderer", "cpu", "-n", "40", "--width", "900", "--height", "560", "--screenshot-dir",
                         dir.path().string(), "--script", dir.file("s.txt", script)},
                        120.0);
}

std::string frameCount(const std::string& film) {
    const test::CliResult r = test::runTool({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                             "stream=nb_read_frames", "-of", "csv=p=0", film});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    return r.out;
}

TEST(ViewerRecording, AScriptRecordsTheViewIntoAFilm) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("record");
    // the frames from the one after `record start` to the one of `record stop`: the 5 of wait 5 and stop's
    const test::CliResult r = view(dir, "wait 3\nrecord start " + dir / "take.mp4" + "\nwait 5\nrecord stop\nwait 1\n");
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(frameCount(dir / "take.mp4"), "6\n");
    EXPECT_EQ(test::filesIn(dir.path()).size(), 2u) << "the script and the film, no temporary";
}

TEST(ViewerRecording, TheRecordButtonStartsAndStopsANumberedFilm) {
    if (const std::string why = formatUnavailable(PictureFormat::Mp4); !why.empty()) GTEST_SKIP() << why;
    TempDir dir("record-button");
    // the Run panel in sight: the headers above it closed
    const test::CliResult r = view(dir, "wait 3\nclick header:data\nclick header:selection\nwait 2\nclick button:record\nwait 8\nclick button:record\nwait 2\n");
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const std::string counted = frameCount(dir / "volumetrics-000.mp4");
    EXPECT_GE(std::stoi(counted), 8) << counted;
    EXPECT_LE(std::stoi(counted), 14) << counted;
}

TEST(ViewerRecording, ABadRecordCommandIsRefusedBeforeTheViewerStarts) {
    TempDir dir("record-bad");
    struct Case {
        std::string script, expected;
    };
    for (const Case& c : {Case{"record start " + dir / "take.png" + "\n", "the name says PNG, and a recording is an MP4 film"},
                          Case{"record start " + dir / "take" + "\n", "the name has no extension"},
                          Case{"record start\n", "expected FILE.mp4"},
                          Case{"record stop " + dir / "x.mp4" + "\n", "takes no file"},
                          Case{"record start " + dir.path().string() + "\n", "expected a name ending in .mp4"},
                          Case{"record pause\n", "unknown value"}}) {
        SCOPED_TRACE(c.script);
        test::expectInputRefused(view(dir, c.script), c.expected);
    }
}

#endif

}  // namespace
}  // namespace vol
