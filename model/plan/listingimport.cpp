#include "listingimport.h"

#include "core/messages.h"
#include "core/text.h"
#include "plan/planjson.h"
#include "json/jsonparser.h"

namespace lpg {

Plan importListing(std::string_view text, const MachineRef& machine, const std::string& name,
                   Messages& messages) {
    Plan plan;
    plan.name = name;
    plan.machine = machine;
    std::string prefix;
    json::ParseResult r = json::parseListing(text, &prefix);
    if (!r) {
        messages.add({Severity::Error,
                      substitute(translate("Plan", "listing: %1"), {r.error->toString()}), -1, "",
                      std::nullopt, "listing.syntax"});
        return plan;
    }
    const json::Value* list = &r.value;
    // Accept a dict that holds the list: {'task_list': [...]}.
    if (list->isObject()) {
        if (const json::Value* inner = list->find("task_list"))
            list = inner;
    }
    if (!list->isArray()) {
        messages.add(
            {Severity::Error,
             substitute(translate("Plan",
                                  "listing: expected a list of task dicts "
                                  "(task_list = [ {'task': …, 'params': {…}}, … ]), got %1"),
                        {json::typeName(list->type())}),
             -1, "task_list", std::nullopt, "listing.shape"});
        return plan;
    }
    int index = 0;
    for (const json::Value& v : list->toArray()) {
        if (!v.isObject()) {
            messages.add({Severity::Error,
                          substitute(translate("Plan", "listing: entry %1 must be a task dict "
                                                       "{'task': …, 'params': {…}}, got %2"),
                                     {std::to_string(index + 1), json::typeName(v.type())}),
                          index, "", std::nullopt, "listing.shape"});
            ++index;
            continue;
        }
        plan.tasks.push_back(taskFromJson(v, index++, messages));
    }
    return plan;
}

} // namespace lpg
