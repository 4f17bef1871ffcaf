#include "engine/export/game_dot.hpp"

#include "geometry/text_io.hpp"

// GCC 12 warns that Boost.Graph's edge iterator (an optional inside
// adj_list_edge_iterator) "may be used uninitialized" once write_graphviz
// is inlined; it is initialised before every use, and the warning is a
// known false positive of that optional, so it is silenced for this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ascat {

namespace {

/// A node of the drawing and the attributes it is written with; empty
/// attributes are not written.
struct Node {
  std::string name;  ///< the DOT node id
  std::string label, shape, style, fillcolor, color, penwidth;
};

struct Edge {
  std::string label, color, penwidth, style;
};

using DotGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, Node, Edge>;
using Vertex = boost::graph_traits<DotGraph>::vertex_descriptor;

/// One colour per robot (cycled beyond eight): computes of robot k are
/// drawn in kPalette[k % 8].
const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

const char* robot_colour(std::size_t robot) { return kPalette[robot % (sizeof kPalette / sizeof kPalette[0])]; }

void attribute(std::ostream& out, bool& first, const char* key, const std::string& value) {
  if (value.empty()) return;
  out << (first ? "[" : ", ") << key << "=" << boost::escape_dot_string(value);
  first = false;
}

/// The configuration in one line: robots in label order, "x,y" when idle and
/// "x,y->x',y'" when moving, separated by "; ".
std::string short_form(const Configuration& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i) s += "; ";
    s += format_point(c[i].l);
    if (!c[i].idle()) s += "->" + format_point(c[i].d);
  }
  return s;
}

/// Builds the drawing: the states to draw, the actions of each, and where
/// their outcomes go.
class DotBuilder {
public:
  DotBuilder(const Explorer& ex, const DotOptions& o) : ex_(ex), g_(ex.graph()), o_(o) {}

  /// The node of state `s`, added the first time.
  Vertex state(StateId s) {
    const auto it = states_.find(s);
    if (it != states_.end()) return it->second;
    Node n;
    n.name = "s" + std::to_string(s);
    n.label = n.name;
    if (s == g_.initial) n.label += " (start)";
    if (o_.configurations) n.label += "\\n" + short_form(ex_.state(s));
    n.shape = "ellipse";
    if (s == g_.initial) n.penwidth = "2.5";
    if (g_.collision[s]) {
      n.shape = "doubleoctagon";
      n.style = "filled";
      n.fillcolor = "#f8cecc";
      ++out_.collision_states;
    }
    if (!g_.explored[s]) {
      n.label += "\\nunexplored";
      n.style = n.style.empty() ? "dashed" : n.style + ",dashed";
      ++out_.unexplored_states;
    }
    ++out_.states;
    const Vertex v = boost::add_vertex(n, graph_);
    states_.emplace(s, v);
    return v;
  }

  /// Action `a` of state `s` (its index `k` there), its chance node and its
  /// outcomes; a target for which `drawn` is false goes to the `more` node.
  template <class Drawn>
  void action(StateId s, std::uint64_t a, std::uint64_t k, const Drawn& drawn) {
    const ActionInfo& info = g_.actions[a];
    Node n;
    n.name = "s" + std::to_string(s) + "a" + std::to_string(k);
    n.label = (info.compute ? "c" : "m") + std::to_string(info.robot);
    n.shape = "box";
    Edge in;
    if (info.compute) {
      n.style = "filled";
      n.fillcolor = robot_colour(info.robot);
      in.color = robot_colour(info.robot);
      in.penwidth = "2";
    } else {
      n.style = "rounded";
    }
    ++out_.chance_nodes;
    const Vertex from = state(s);
    const Vertex node = boost::add_vertex(n, graph_);
    boost::add_edge(from, node, in, graph_);
    // Outcomes onto the same state are summed: one edge per target.
    std::map<StateId, Rational> by_target;
    for (auto t = g_.target_begin[a]; t < g_.target_begin[a + 1]; ++t) by_target[g_.targets[t]] += g_.probability(t);
    Rational beyond = 0;
    for (const auto& [target, p] : by_target) {
      if (!drawn(target)) {
        beyond += p;
        continue;
      }
      Edge e;
      e.label = format_rational(p);
      boost::add_edge(node, state(target), e, graph_);
    }
    if (sgn(beyond) != 0) {
      Edge e;
      e.label = format_rational(beyond);
      e.style = "dashed";
      boost::add_edge(node, more(), e, graph_);
    }
    if (sgn(g_.escape_mass(a)) != 0) {
      Edge e;
      e.label = format_rational(g_.escape_mass(a));
      e.style = "dotted";
      boost::add_edge(node, escape(), e, graph_);
    }
  }

  GameDot finish(const std::string& title, std::size_t beyond) {
    if (more_) graph_[*more_].label = "... " + std::to_string(beyond) + " more states";
    out_.states_beyond = more_ ? beyond : 0;
    std::ostringstream text;
    const auto vertex_writer = [&](std::ostream& out, Vertex v) {
      const Node& n = graph_[v];
      bool first = true;
      attribute(out, first, "label", n.label);
      attribute(out, first, "shape", n.shape);
      attribute(out, first, "style", n.style);
      attribute(out, first, "fillcolor", n.fillcolor);
      attribute(out, first, "color", n.color);
      attribute(out, first, "penwidth", n.penwidth);
      if (!first) out << "]";
    };
    const auto edge_writer = [&](std::ostream& out, boost::graph_traits<DotGraph>::edge_descriptor e) {
      const Edge& d = graph_[e];
      bool first = true;
      attribute(out, first, "label", d.label);
      attribute(out, first, "color", d.color);
      attribute(out, first, "penwidth", d.penwidth);
      attribute(out, first, "style", d.style);
      if (!first) out << "]";
    };
    const auto graph_writer = [&](std::ostream& out) {
      out << "label=" << boost::escape_dot_string(title) << ";\nlabelloc=t;\nrankdir=LR;\n";
    };
    boost::write_graphviz(text, graph_, vertex_writer, edge_writer, graph_writer, boost::get(&Node::name, graph_));
    out_.text = text.str();
    return out_;
  }

private:
  Vertex more() {
    if (!more_) {
      Node n;
      n.name = "more";
      n.shape = "note";
      more_ = boost::add_vertex(n, graph_);
    }
    return *more_;
  }

  Vertex escape() {
    if (!escape_) {
      Node n;
      n.name = "escape";
      n.label = "escapes the explored game\\n(truncated distribution or dropped successors)";
      n.shape = "plaintext";
      escape_ = boost::add_vertex(n, graph_);
    }
    return *escape_;
  }

  const Explorer& ex_;
  const GameGraph& g_;
  const DotOptions& o_;
  DotGraph graph_;
  std::map<StateId, Vertex> states_;
  std::optional<Vertex> more_, escape_;
  GameDot out_;
};

}  // namespace

GameDot write_game_dot(const Explorer& ex, const EndComponents& ec, std::size_t component, const DotOptions& o,
                       const std::string& title) {
  const GameGraph& g = ex.graph();
  if (component >= ec.components.size()) throw std::logic_error("write_game_dot: no such end component");
  DotBuilder b(ex, o);
  const ComponentList::View states = ec.components[component];
  // States first, in id order, so that the nodes are listed as the
  // component is; then each state's kept actions in the game's order.
  for (StateId s : states) b.state(s);
  for (StateId s : states) {
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      // Kept actions stay inside the component: every target is drawn.
      if (ec.action_kept[a]) b.action(s, a, a - g.first_action(s), [](StateId) { return true; });
    }
  }
  return b.finish(title, 0);
}

GameDot write_game_dot(const Explorer& ex, const DotOptions& o, const std::string& title) {
  const GameGraph& g = ex.graph();
  if (o.max_states == 0) throw std::logic_error("write_game_dot: max_states is 0");
  const std::size_t n = std::min(o.max_states, g.states());
  DotBuilder b(ex, o);
  for (StateId s = 0; s < n; ++s) b.state(s);
  const auto drawn = [n](StateId t) { return t < n; };
  for (StateId s = 0; s < n; ++s) {
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) b.action(s, a, a - g.first_action(s), drawn);
  }
  return b.finish(title, g.states() - n);
}

}  // namespace ascat
