// Linked into every test executable of the tsan preset (GLASSBOT_TSAN): OpenCV runs its parallel
// loops on the calling thread. Debian's OpenCV hands them to TBB, which is not TSan-instrumented:
// TSan sees a TBB worker touch a loop body's memory but not the hand-over and join around it, and
// reports the caller's next use of that memory as a race, in every thread that calls OpenCV.
// Without TBB workers, every access TSan sees is on one of our threads (sweep jobs, the frame
// worker, detector threads, datagen jobs), whose synchronisation it does see: those stay checked.
#include <opencv2/core.hpp>

namespace {
const bool kOpenCvSerial = (cv::setNumThreads(0), true);
}  // namespace
