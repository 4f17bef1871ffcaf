#pragma once
// Two explorations compared field by field and byte for byte: what the
// checkpoint, arithmetic-path and thread-count tests require to be equal.
#include "engine/explore/explorer.hpp"

#include <gtest/gtest.h>

namespace ascat::test {

/// The same exploration, compared field by field and byte for byte (the
/// seconds, the memory and the store's capacities aside).
inline void expect_same_exploration(const Explorer& a, const Explorer& b) {
  ASSERT_EQ(a.store().size(), b.store().size());
  for (StateId s = 0; s < a.store().size(); ++s) ASSERT_EQ(a.store().encoding(s), b.store().encoding(s)) << s;
  const GameGraph &ga = a.graph(), &gb = b.graph();
  EXPECT_EQ(ga.robots, gb.robots);
  EXPECT_EQ(ga.action_begin, gb.action_begin);
  ASSERT_EQ(ga.actions.size(), gb.actions.size());
  for (std::size_t i = 0; i < ga.actions.size(); ++i) {
    ASSERT_EQ(ga.actions[i].robot, gb.actions[i].robot) << i;
    ASSERT_EQ(ga.actions[i].compute, gb.actions[i].compute) << i;
    ASSERT_EQ(ga.actions[i].escape, gb.actions[i].escape) << i;
  }
  EXPECT_EQ(ga.target_begin, gb.target_begin);
  EXPECT_EQ(ga.targets, gb.targets);
  EXPECT_EQ(ga.explored, gb.explored);
  // The probabilities, escapes and coins, and the table of their values.
  EXPECT_EQ(ga.target_probability, gb.target_probability);
  EXPECT_EQ(ga.action_values, gb.action_values);
  EXPECT_EQ(ga.value_pairs, gb.value_pairs);
  EXPECT_EQ(ga.values, gb.values);
  EXPECT_EQ(ga.collision, gb.collision);
  const ExplorationStats &sa = a.stats(), &sb = b.stats();
  EXPECT_EQ(sa.states, sb.states);
  EXPECT_EQ(sa.expanded, sb.expanded);
  EXPECT_EQ(sa.actions, sb.actions);
  EXPECT_EQ(sa.transitions, sb.transitions);
  EXPECT_EQ(sa.dropped, sb.dropped);
  EXPECT_EQ(sa.truncated_actions, sb.truncated_actions);
  EXPECT_EQ(sa.max_depth_reached, sb.max_depth_reached);
  EXPECT_EQ(sa.stop, sb.stop);
  EXPECT_EQ(a.integer_states(), b.integer_states());
  EXPECT_EQ(a.exact_fallbacks(), b.exact_fallbacks());
}

}  // namespace ascat::test
