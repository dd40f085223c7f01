// Known-bad code that the sanitizer build must catch (tests sanitizer_catches_*): a read past a heap block
// (AddressSanitizer) and a signed overflow (UndefinedBehaviorSanitizer). Exits 0 when nothing caught it.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  volatile int index = 8;  // volatile: neither bug is visible to the optimiser
  if (std::strcmp(argv[1], "heap") == 0) {
    int* block = static_cast<int*>(std::malloc(8 * sizeof(int)));
    for (int i = 0; i < 8; ++i) block[i] = i;
    std::printf("%d\n", block[index]);
    std::free(block);
  } else if (std::strcmp(argv[1], "overflow") == 0) {
    volatile int big = std::numeric_limits<int>::max();
    std::printf("%d\n", big + index);
  } else {
    return 2;
  }
  return 0;
}
