#pragma once
// The distribution file ("rrtbench-distribution/2", format in core/distribution.h): writing it,
// and reading it back for the scenario it was collected for.
#include <string>

#include "core/distribution.h"
#include "core/json_reader.h"
#include "core/learning/learner_registry.h"
#include "core/scenario.h"

namespace rrtbench {

/// The file format above; "collection" is collection_info (an object); the sections are those
/// of `learners` that d has (builtin_learners() in the first form). Throws std::invalid_argument
/// when d has a section no learner of the table owns.
OrderedJson distribution_to_json(const Distribution& d, const OrderedJson& collection_info);
OrderedJson distribution_to_json(const Distribution& d, const OrderedJson& collection_info,
                                 const LearnerTable& learners);
/// Same, writing d.collection.
OrderedJson distribution_to_json(const Distribution& d);

/// Reads and checks a distribution (see the format above) for the scenario `expected`. Throws
/// std::runtime_error "FILE: what is wrong" (file is only used in messages). The result's
/// `collection` is the file's "collection" object.
Distribution distribution_from_json(const Json& j, const std::string& file,
                                    const Scenario& expected, const LearnerTable& learners = builtin_learners());
/// Parses `text` (parse_json: syntax, duplicate keys, nesting) and calls distribution_from_json;
/// text that is not JSON is a std::runtime_error "FILE: ..." too.
Distribution distribution_from_text(const std::string& text, const std::string& file, const Scenario& expected);
/// Reads `path` (core/text_file.h) and calls distribution_from_text.
Distribution load_distribution_file(const std::string& path, const Scenario& expected);

}  // namespace rrtbench
