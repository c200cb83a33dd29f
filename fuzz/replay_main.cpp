// Runs a fuzz target without libFuzzer, so CTest can run it with the normal compiler (and under
// the sanitizers of the asan preset): every file of the seed and regression corpora, then
// --mutations N inputs derived from them by seeded pseudo-random mutations — the same inputs on
// every run and every machine, so a failure always reproduces.
//
// Usage: fuzz_<target> [--mutations N] [--seed S] [--timeout S] PATH…
//        (PATH: an input file or a directory of inputs; --timeout: seconds per input, default 10
//        as in scripts/fuzz.sh, 0 = none)
//
// An input that crashes the target, or runs longer than the timeout, is written to the working
// directory (crash-<target>-input<n> or crash-<target>-seed<s>-mutation<n>); copy it to
// fuzz/regression/<corpus>/ so it is replayed from then on.

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// The input being run, for the crash handler (it may only use async-signal-safe calls).
const std::string* volatile g_current = nullptr;
char g_crashFile[4096] = "crash-input";

void writeAll(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void writeText(int fd, const char* text) {
    writeAll(fd, text, std::strlen(text));
}

void saveCurrent(const char* what) {
    if (!g_current)
        return;
    const int fd = ::open(g_crashFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
        return;
    writeAll(fd, g_current->data(), g_current->size());
    ::close(fd);
    writeText(2, "\nreplay: the input that ");
    writeText(2, what);
    writeText(2, " is in ");
    writeText(2, g_crashFile);
    writeText(2, "\n");
}

extern "C" void onCrash(int sig) {
    saveCurrent("crashed");
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

extern "C" void onTimeout(int) {
    saveCurrent("timed out");
    ::_exit(1);
}

void run(const std::string& input, unsigned timeout) {
    g_current = &input;
    ::alarm(timeout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    ::alarm(0);
    g_current = nullptr;
}

//! splitmix64: small, fast and the same sequence everywhere (unlike the standard distributions).
class Rng {
public:
    explicit Rng(std::uint64_t seed)
        : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    //! Uniform enough in [0, n) for n > 0.
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

private:
    std::uint64_t state_;
};

// Tokens of the two input languages (plan JSON, the paper's Python literals).
constexpr std::array<std::string_view, 25> kTokens = {
    "{",    "}",     "[",    "]",    ",",       ":",   "\"",       "'",  "null",
    "true", "false", "None", "True", "NaN",     "nan", "Infinity", "\n", "  ",
    "-",    ".",     "e",    "#",    "\\u0000", "\\",  "\"\":"};

// Numbers at the edges of what the readers and the mechanics accept.
constexpr std::array<std::string_view, 28> kNumbers = {
    "0",      "-0",    "1",      "-1",         "0.5",    "2",          "90",
    "-90",    "180",   "360",    "1e-9",       "1e-300", "5e-324",     "1e308",
    "-1e308", "1e400", "0.0001", "100000",     "1e6",    "4294967296", "9999999999",
    "1.5e+3", "-.5",   "01",     "2147483648", "NaN",    "Infinity",   "-Infinity"};

constexpr std::size_t kMaxLength = 65536; // as scripts/fuzz.sh's -max_len

//! Derives inputs from the corpus: mostly by changing values and whole lines, which keeps most
//! inputs readable so that they reach the checks and the mechanics, otherwise byte by byte.
class Mutator {
public:
    explicit Mutator(const std::vector<std::string>& inputs)
        : inputs_(inputs) {
        // Every short quoted string of the corpus (keys, task names, presets, "append" …).
        for (const std::string& in : inputs)
            for (std::size_t i = 0; i < in.size(); ++i) {
                if (in[i] != '"' && in[i] != '\'')
                    continue;
                const std::size_t close = in.find(in[i], i + 1);
                if (close == std::string::npos || close - i > 64)
                    continue;
                const std::string text = in.substr(i + 1, close - i - 1);
                if (text.find('\n') == std::string::npos)
                    strings_.push_back(text);
                i = close;
            }
        std::sort(strings_.begin(), strings_.end());
        strings_.erase(std::unique(strings_.begin(), strings_.end()), strings_.end());
        if (strings_.empty())
            strings_.emplace_back();
    }

    std::string next(Rng& rng) const {
        std::string s = inputs_[rng.below(inputs_.size())];
        const bool bytes = rng.below(4) == 0;
        const std::size_t steps = 1 + rng.below(bytes ? 4 : 3);
        for (std::size_t step = 0; step < steps; ++step) {
            if (bytes)
                mutateBytes(s, rng);
            else
                mutateValues(s, rng);
            if (s.size() > kMaxLength)
                s.resize(kMaxLength);
        }
        return s;
    }

private:
    static std::size_t findFrom(const std::string& s, std::size_t pos, std::string_view chars) {
        const std::size_t at = s.find_first_of(chars, pos);
        return at != std::string::npos ? at : s.find_first_of(chars);
    }

    //! [begin, end) of the line around pos, with its newline.
    static std::pair<std::size_t, std::size_t> lineAt(const std::string& s, std::size_t pos) {
        const std::size_t nl = pos == 0 ? std::string::npos : s.rfind('\n', pos - 1);
        const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
        const std::size_t end = s.find('\n', pos);
        return {begin, end == std::string::npos ? s.size() : end + 1};
    }

    void mutateValues(std::string& s, Rng& rng) const {
        if (s.empty())
            return;
        const std::size_t pos = rng.below(s.size());
        switch (rng.below(6)) {
        case 0:
        case 1: { // a number becomes another
            std::size_t b = findFrom(s, pos, "0123456789");
            if (b == std::string::npos)
                break;
            while (b > 0 && (s[b - 1] == '-' || s[b - 1] == '.' ||
                             std::isdigit(static_cast<unsigned char>(s[b - 1]))))
                --b;
            std::size_t e = s.find_first_not_of("0123456789.eE+-", b);
            if (e == std::string::npos)
                e = s.size();
            s.replace(b, e - b, kNumbers[rng.below(kNumbers.size())]);
            break;
        }
        case 2: { // a quoted string becomes another of the corpus
            const std::size_t open = findFrom(s, pos, "\"'");
            const std::size_t close = open == std::string::npos ? open : s.find(s[open], open + 1);
            if (close == std::string::npos)
                break;
            s.replace(open + 1, close - open - 1, strings_[rng.below(strings_.size())]);
            break;
        }
        case 3: { // a line goes
            const auto [b, e] = lineAt(s, pos);
            s.erase(b, e - b);
            break;
        }
        case 4: { // a line is repeated
            const auto [b, e] = lineAt(s, pos);
            s.insert(b, s.substr(b, e - b));
            break;
        }
        default: { // a line of another input is inserted
            const std::string& other = inputs_[rng.below(inputs_.size())];
            if (other.empty())
                break;
            const auto [ob, oe] = lineAt(other, rng.below(other.size()));
            s.insert(lineAt(s, pos).first, other, ob, oe - ob);
            break;
        }
        }
    }

    void mutateBytes(std::string& s, Rng& rng) const {
        const std::size_t pos = s.empty() ? 0 : rng.below(s.size());
        switch (rng.below(8)) {
        case 0: // flip one bit
            if (!s.empty())
                s[pos] = static_cast<char>(s[pos] ^ (1 << rng.below(8)));
            break;
        case 1: // any byte
            if (!s.empty())
                s[pos] = static_cast<char>(rng.below(256));
            break;
        case 2: // insert a token
            s.insert(pos, kTokens[rng.below(kTokens.size())]);
            break;
        case 3: // erase a few bytes
            if (!s.empty())
                s.erase(pos, 1 + rng.below(16));
            break;
        case 4: { // copy a chunk of the input elsewhere in it
            if (s.empty())
                break;
            const std::string chunk = s.substr(rng.below(s.size()), 1 + rng.below(32));
            s.insert(rng.below(s.size() + 1), chunk);
            break;
        }
        case 5: { // splice in a chunk of another input
            const std::string& other = inputs_[rng.below(inputs_.size())];
            if (other.empty())
                break;
            const std::size_t from = rng.below(other.size());
            const std::size_t len = 1 + rng.below(std::min<std::size_t>(other.size() - from, 256));
            if (rng.below(2) == 0 || s.empty())
                s.insert(pos, other, from, len);
            else
                s.replace(pos, len, other, from, len);
            break;
        }
        case 6: // truncate
            s.resize(pos);
            break;
        default: // one byte many times (deep nesting, long numbers)
            if (!s.empty())
                s.insert(pos, 1 + rng.below(512), s[pos]);
            break;
        }
    }

    const std::vector<std::string>& inputs_;
    std::vector<std::string> strings_;
};

bool readInputs(const std::filesystem::path& p, std::vector<std::string>& inputs) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
        for (const auto& e : std::filesystem::directory_iterator(p, ec))
            if (e.is_regular_file())
                files.push_back(e.path());
    } else if (std::filesystem::is_regular_file(p, ec)) {
        files.push_back(p);
    } else {
        std::fprintf(stderr, "replay: %s: no such file or directory\n", p.string().c_str());
        return false;
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        if (!in) {
            std::fprintf(stderr, "replay: cannot read %s\n", f.string().c_str());
            return false;
        }
        inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return true;
}

bool parseCount(const char* text, std::uint64_t& value) {
    char* end = nullptr;
    errno = 0;
    value = std::strtoull(text, &end, 10);
    return errno == 0 && end != text && *end == '\0';
}

} // namespace

int main(int argc, char** argv) {
    std::uint64_t mutations = 0;
    std::uint64_t seed = 1;
    std::uint64_t timeout = 10;
    std::vector<std::string> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        std::uint64_t* value = arg == "--mutations" ? &mutations
                               : arg == "--seed"    ? &seed
                               : arg == "--timeout" ? &timeout
                                                    : nullptr;
        if (!value) {
            if (!readInputs(argv[i], inputs))
                return 2;
            continue;
        }
        if (i + 1 >= argc || !parseCount(argv[i + 1], *value)) {
            std::fprintf(stderr, "replay: %s needs a number\n", argv[i]);
            return 2;
        }
        ++i;
    }
    if (timeout > 86400) {
        std::fprintf(stderr, "replay: --timeout is at most 86400 s\n");
        return 2;
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "replay: no inputs\n");
        return 1;
    }

    // Crash files go to the working directory, named with its full path in the message.
    std::error_code ec;
    const std::string prefix = (std::filesystem::current_path(ec) /
                                ("crash-" + std::filesystem::path(argv[0]).filename().string()))
                                   .string();
    for (int sig : {SIGABRT, SIGSEGV, SIGILL, SIGFPE, SIGBUS})
        std::signal(sig, onCrash);
    std::signal(SIGALRM, onTimeout);
    const auto limit = static_cast<unsigned>(timeout);

    const auto start = std::chrono::steady_clock::now();
    for (std::size_t n = 0; n < inputs.size(); ++n) {
        std::snprintf(g_crashFile, sizeof g_crashFile, "%s-input%zu", prefix.c_str(), n);
        run(inputs[n], limit);
    }
    const Mutator mutator(inputs);
    Rng rng(seed);
    for (std::uint64_t n = 0; n < mutations; ++n) {
        const std::string input = mutator.next(rng);
        std::snprintf(g_crashFile, sizeof g_crashFile, "%s-seed%llu-mutation%llu", prefix.c_str(),
                      static_cast<unsigned long long>(seed), static_cast<unsigned long long>(n));
        run(input, limit);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("replayed %zu inputs and %llu mutations (seed %llu) in %.2f s\n", inputs.size(),
                static_cast<unsigned long long>(mutations), static_cast<unsigned long long>(seed),
                seconds);
    return 0;
}
