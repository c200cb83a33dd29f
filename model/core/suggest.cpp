#include "suggest.h"

#include "text.h"

#include <algorithm>

namespace lpg {

namespace {
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}
} // namespace

std::string closestMatch(std::string_view word, const std::vector<std::string_view>& candidates) {
    std::string best;
    std::size_t bestDist = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDist) {
            bestDist = d;
            best = std::string(c);
        }
    }
    return best;
}

std::string didYouMean(std::string_view word, const std::vector<std::string_view>& candidates) {
    const std::string m = closestMatch(word, candidates);
    if (m.empty())
        return {};
    return substitute(translate("Messages", " (did you mean \"%1\"?)"), {m});
}

} // namespace lpg
