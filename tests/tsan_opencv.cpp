// Linked into every test executable of the tsan preset (GLASSBOT_TSAN), so that what TSan reports
// is about our threads. OpenCV's libraries are not TSan-instrumented, which hides two kinds of
// synchronisation from it; this file takes both out of the picture before any thread starts, and
// keeps every access our own threads make (sweep jobs, the frame worker, detector threads,
// datagen jobs) checked:
//
// - OpenCV runs its parallel loops on the calling thread. Debian's OpenCV hands them to TBB, whose
//   workers TSan sees touch a loop body's memory but not the hand-over and join around it: it
//   would report the caller's next use of that memory as a race, in every thread that calls
//   OpenCV.
// - OpenCV's function-local statics are made on one thread before the first test (in a test
//   environment's SetUp, not at load: listing the tests must not start GDAL). The first call to
//   make one passes through the C++ guard, which TSan intercepts; a later thread's call only
//   reads the guard byte, inline in the uninstrumented library, so TSan sees that thread read
//   what the first wrote with nothing between. imgcodecs' codec registry (every cv::imencode and
//   cv::imread) is one; the operation objects of matrix expressions, one per kind, are
//   suppressed instead (tests/tsan.supp).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace {

const bool kOpenCvSerial = (cv::setNumThreads(0), true);

class OpenCvStatics : public ::testing::Environment {
 public:
  void SetUp() override {
    const cv::Mat pixel(1, 1, CV_8UC1, cv::Scalar(0));
    std::vector<uchar> png;
    cv::imencode(".png", pixel, png);  // the codec registry (GDAL's drivers among it)
  }
};

::testing::Environment* const kOpenCvStatics =
    ::testing::AddGlobalTestEnvironment(new OpenCvStatics);

}  // namespace
