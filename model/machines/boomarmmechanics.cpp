// Mechanics of the boom–arm crane (model.md §4) — implemented with the mechanics issue.
#include "machines/boomarmcrane.h"

namespace lpg {

std::vector<ChannelSpec> BoomArmCrane::channels() const
{
    return {};
}

void BoomArmCrane::evaluate(const SampleBlock&) const {}

} // namespace lpg
