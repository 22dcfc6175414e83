// The control experiment of the ThreadSanitizer run: two threads call a
// batch with the same output array, which the header forbids. The library
// built with -Zsanitizer=thread must make ThreadSanitizer report the race
// inside it (run.sh expects a "data race" report and TSan's exit code);
// otherwise the instrumented run of test_threads would prove nothing.
#include <graspspan.h>

#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

int main() {
  static const float p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  std::vector<graspspan_grasp> grasps(64);
  for (auto& g : grasps) {
    for (int k = 0; k < 4; ++k) {
      g.contacts[k] = {{p[k][0], p[k][1], p[k][2]}, {-p[k][0], -p[k][1], -p[k][2]}, 0.5f};
    }
  }
  std::vector<unsigned char> shared(grasps.size());  // one output for both threads
  // Both threads start writing together and keep at it, so the writes
  // overlap in time as well as being unordered.
  std::atomic<int> ready{0};
  auto job = [&] {
    std::size_t first = 0;
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    for (int r = 0; r < 500; ++r) {
      (void)graspspan_filter_batch_indexed(grasps.data(), grasps.size(),
                                           reinterpret_cast<bool*>(shared.data()), &first);
    }
  };
  std::thread a(job);
  std::thread b(job);
  a.join();
  b.join();
  std::printf("two threads wrote one output array\n");
  return 0;
}
