// Replays fuzz inputs without libFuzzer: every file named on the command line, or found in a directory named on
// it, goes once through LLVMFuzzerTestOneInput, each in its own child process so that one violation (an abort)
// does not hide the next. This is the ctests `fuzz.corpus` and `fuzz.regressions`, built with the project's
// ordinary compiler; it prints "no invariant violated" only if every input passed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (int a = 1; a < argc; ++a) {
        const fs::path p = argv[a];
        if (fs::is_directory(p)) {
            for (const auto& e : fs::directory_iterator(p))
                if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().filename() != "README.md")
                    files.push_back(e.path());
        } else if (fs::exists(p)) {
            files.push_back(p);
        } else {
            std::fprintf(stderr, "replay: %s does not exist\n", argv[a]);
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    int violated = 0;
    for (const auto& f : files) {
        std::ifstream s(f, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
        std::fflush(nullptr);
        const pid_t child = fork();
        if (child == 0) {
            LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
            std::fflush(nullptr);
            _exit(0);
        }
        int status = 0;
        waitpid(child, &status, 0);
        if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
            std::fprintf(stderr, "replay: VIOLATED by %s\n", f.c_str());
            ++violated;
        }
    }
    if (violated) {
        std::printf("replay: %zu inputs, %d violated an invariant\n", files.size(), violated);
        return 1;
    }
    std::printf("replay: %zu inputs, no invariant violated\n", files.size());
    return 0;
}
