// A learner is its own files plus one registry entry: a test-only learner ("mean", the mean of
// the normalised samples), defined here and added to a table built from builtin_learners(),
// fits, writes and reads through the distribution file like the built-in ones.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/distribution_file.h"
#include "core/learning/learner_registry.h"
#include "tests/learned_sections.h"

namespace rrtbench {
namespace {

struct SampleMean final : LearnedSection {
  State mean{};
};

class MeanLearner final : public Learner {
 public:
  std::string_view name() const override { return "mean"; }
  std::string_view section() const override { return "mean"; }
  std::string_view description() const override { return "the mean of the normalised samples (test only)"; }
  bool derived() const override { return false; }
  bool in_format_v1() const override { return false; }
  bool section_is_array() const override { return true; }
  std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace&) const override {
    auto s = std::make_shared<SampleMean>();
    for (const State& r : d.normalised)
      for (int i = 0; i < d.dim; ++i) s->mean[i] += r[i] / static_cast<double>(d.m());
    return s;
  }
  OrderedJson write(const LearnedSection& fitted, const Distribution& d) const override {
    return coords_json(static_cast<const SampleMean&>(fitted).mean, d.dim);
  }
  std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const override {
    auto v = read_numbers(in.ctx, j, in.pointer, in.d.dim);
    in.throw_if_any();
    auto s = std::make_shared<SampleMean>();
    for (int i = 0; i < in.d.dim; ++i) {
      if (!((*v)[static_cast<std::size_t>(i)] >= 0.0 && (*v)[static_cast<std::size_t>(i)] <= 1.0))
        in.errors.fail(json_pointer_child(in.pointer, static_cast<std::size_t>(i)), "is outside [0, 1]");
      s->mean[i] = (*v)[static_cast<std::size_t>(i)];
    }
    return s;
  }
};

StateSpace square() {
  StateSpace space;
  space.dim = 2;
  space.names = {"a", "b"};
  space.is_angle = {false, false};
  space.lower = {0.0, 0.0};
  space.upper = {2.0, 4.0};
  return space;
}

Scenario scenario_of(const StateSpace& space) {
  Scenario s;
  s.name = "learner-test";
  s.content_hash = 3;
  s.space = space;
  return s;
}

TEST(Learners, TheBuiltInTableIsTheFilesSectionOrder) {
  std::vector<std::string> sections;
  for (const auto& l : builtin_learners().all()) sections.emplace_back(l->section());
  EXPECT_EQ(sections, (std::vector<std::string>{"histograms", "joint", "kde", "gmm"}));
}

TEST(Learners, ATestLearnerRoundTripsThroughTheFile) {
  const StateSpace space = square();
  const LearnerTable table = builtin_learners().with(std::make_shared<MeanLearner>());
  Distribution d = make_distribution("learner-test", 3, space, {{0.5, 1.0}, {1.5, 3.0}, {1.0, 2.0}, {2.0, 4.0}}, 4, 2,
                                     table);
  fit_learners(d, space, table);
  ASSERT_NE(d.section<SampleMean>("mean"), nullptr);
  EXPECT_DOUBLE_EQ(d.section<SampleMean>("mean")->mean[0], 0.625);  // (0.25 + 0.75 + 0.5 + 1) / 4
  EXPECT_DOUBLE_EQ(d.section<SampleMean>("mean")->mean[1], 0.625);

  const OrderedJson j = distribution_to_json(d, OrderedJson::object(), table);
  EXPECT_EQ(j.items().begin().key(), "format");
  std::string last;
  for (const auto& item : j.items()) last = item.key();
  EXPECT_EQ(last, "mean");  // appended after the built-in sections
  EXPECT_EQ(j["mean"], OrderedJson::array({0.625, 0.625}));

  const Distribution back = distribution_from_json(Json::parse(j.dump()), "m.json", scenario_of(space), table);
  ASSERT_NE(back.section<SampleMean>("mean"), nullptr);
  EXPECT_EQ(back.section<SampleMean>("mean")->mean, d.section<SampleMean>("mean")->mean);
  EXPECT_EQ(histograms_of(back).counts, histograms_of(d).counts);  // the built-in ones still read

  // Its own checks run on reading, with the file and pointer in the message.
  Json bad = Json::parse(j.dump());
  bad["mean"][1] = 1.5;
  try {
    (void)distribution_from_json(bad, "m.json", scenario_of(space), table);
    ADD_FAILURE() << "accepted a mean outside the unit box";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "m.json: /mean/1: is outside [0, 1]");
  }
  // The built-in table does not know the section: an unknown key, and writing refuses it.
  try {
    (void)distribution_from_json(Json::parse(j.dump()), "m.json", scenario_of(space));
    ADD_FAILURE() << "the built-in table read a section it has no learner for";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "m.json: /mean: unknown key \"mean\"");
  }
  EXPECT_THROW((void)distribution_to_json(d, OrderedJson::object()), std::invalid_argument);
  // Without its section the file still reads (a fitted learner's section is optional).
  Json without = Json::parse(j.dump());
  without.erase("mean");
  EXPECT_EQ(distribution_from_json(without, "m.json", scenario_of(space), table).section<SampleMean>("mean"), nullptr);
}

TEST(Learners, ATableRefusesATakenSection) {
  EXPECT_THROW((void)builtin_learners().with(builtin_learners().all().front()), std::invalid_argument);
}

}  // namespace
}  // namespace rrtbench
