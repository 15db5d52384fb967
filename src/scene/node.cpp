// SPDX-License-Identifier: MIT
// NodeTree: index-based hierarchy and its depth-first traversal (node.h).
#include "scene/node.h"

#include <algorithm>
#include <utility>

#include "util/check.h"

namespace sgl {

const NodeTree::Node& NodeTree::node(NodeId id) const {
    CHECK_LT(id, nodes_.size());
    return nodes_[id];
}

NodeTree::Node& NodeTree::node(NodeId id) {
    CHECK_LT(id, nodes_.size());
    return nodes_[id];
}

NodeId NodeTree::addRoot(std::string name, const mat4& parentFromLocal) {
    CHECK_LT(nodes_.size(), std::size_t(NoNode));
    const NodeId id = NodeId(nodes_.size());
    Node n;
    n.name = std::move(name);
    n.parentFromLocal = parentFromLocal;
    nodes_.push_back(std::move(n));
    return id;
}

NodeId NodeTree::addChild(NodeId parent, std::string name, const mat4& parentFromLocal) {
    CHECK(contains(parent));
    const NodeId id = addRoot(std::move(name), parentFromLocal);
    nodes_[id].parent = parent;
    nodes_[parent].children.push_back(id);
    return id;
}

const std::string& NodeTree::name(NodeId id) const { return node(id).name; }
NodeId NodeTree::parent(NodeId id) const { return node(id).parent; }
const std::vector<NodeId>& NodeTree::children(NodeId id) const { return node(id).children; }

std::vector<NodeId> NodeTree::roots() const {
    std::vector<NodeId> r;
    for (NodeId id = 0; id < nodes_.size(); ++id)
        if (nodes_[id].parent == NoNode) r.push_back(id);
    return r;
}

const mat4& NodeTree::parentFromLocal(NodeId id) const { return node(id).parentFromLocal; }

void NodeTree::setParentFromLocal(NodeId id, const mat4& parentFromLocal) {
    node(id).parentFromLocal = parentFromLocal;
}

void NodeTree::setAnimation(NodeId id, LocalAnimation animation) {
    node(id).animation = std::move(animation);
}

bool NodeTree::isAnimated(NodeId id) const { return bool(node(id).animation); }

mat4 NodeTree::parentFromLocalAt(NodeId id, double timeSeconds) const {
    const Node& n = node(id);
    return n.animation ? n.animation(timeSeconds) : n.parentFromLocal;
}

bool NodeTree::isAncestorOrSelf(NodeId ancestor, NodeId id) const {
    CHECK(contains(ancestor));
    for (NodeId a = id; a != NoNode; a = node(a).parent)
        if (a == ancestor) return true;
    return false;
}

void NodeTree::setParent(NodeId id, NodeId newParent) {
    CHECK(contains(id));
    if (newParent != NoNode) CHECK(!isAncestorOrSelf(id, newParent));
    // Unlink from the old parent, then append to the new one.
    const NodeId oldParent = nodes_[id].parent;
    if (oldParent != NoNode) {
        std::vector<NodeId>& siblings = nodes_[oldParent].children;
        siblings.erase(std::find(siblings.begin(), siblings.end(), id));
    }
    nodes_[id].parent = newParent;
    if (newParent != NoNode) nodes_[newParent].children.push_back(id);
}

mat4 NodeTree::worldFromLocal(NodeId id, double timeSeconds) const {
    // Accumulate from the node upward: worldFromLocal = L(root) * ... * L(parent) * L(id).
    mat4 m = parentFromLocalAt(id, timeSeconds);
    for (NodeId a = node(id).parent; a != NoNode; a = nodes_[a].parent)
        m = parentFromLocalAt(a, timeSeconds) * m;
    return m;
}

void NodeTree::traverse(
    double timeSeconds,
    const std::function<void(NodeId, const mat4& worldFromLocal)>& visit) const {
    // An explicit stack (no recursion, so deep chains are fine). Children are pushed in
    // reverse so that they pop in order.
    struct Entry {
        NodeId id;
        mat4 worldFromParent;
    };
    std::vector<Entry> stack;
    const std::vector<NodeId> rootIds = roots();
    for (auto it = rootIds.rbegin(); it != rootIds.rend(); ++it) stack.push_back({*it, mat4()});
    while (!stack.empty()) {
        const Entry e = stack.back();
        stack.pop_back();
        const mat4 worldFromLocal = e.worldFromParent * parentFromLocalAt(e.id, timeSeconds);
        visit(e.id, worldFromLocal);
        const std::vector<NodeId>& kids = nodes_[e.id].children;
        for (auto it = kids.rbegin(); it != kids.rend(); ++it)
            stack.push_back({*it, worldFromLocal});
    }
}

std::vector<mat4> NodeTree::worldFromLocalAll(double timeSeconds) const {
    std::vector<mat4> all(nodes_.size());
    traverse(timeSeconds, [&all](NodeId id, const mat4& m) { all[id] = m; });
    return all;
}

}  // namespace sgl
