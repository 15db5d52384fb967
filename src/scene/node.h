// SPDX-License-Identifier: MIT
// A node hierarchy (scene graph) stored by index: each node has a local transform
// parentFromLocal, an optional animation of it, one parent and ordered children, and
// worldFromLocal = worldFromParent * parentFromLocal. Nodes are never removed, so a NodeId
// stays valid for the life of the tree. Time is always a parameter (seconds, any origin the
// caller picks); nothing here reads a clock. Holds transforms only: what a node draws is the
// caller's business (keep a table indexed by NodeId). Used by scene renderers and the apps.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "math/mat.h"

namespace sgl {

/// Index of a node in its NodeTree (dense, in creation order, starting at 0).
using NodeId = std::uint32_t;
/// "No node": the parent of a root.
constexpr NodeId NoNode = 0xffffffffu;

/// An animated local transform: parentFromLocal as a function of time in seconds.
using LocalAnimation = std::function<mat4(double timeSeconds)>;

class NodeTree {
  public:
    /// Adds a node with no parent (a root; a tree may have several). Returns its id.
    NodeId addRoot(std::string name, const mat4& parentFromLocal = mat4());
    /// Adds a node as the last child of `parent` (which must exist). Returns its id.
    NodeId addChild(NodeId parent, std::string name, const mat4& parentFromLocal = mat4());

    /// Number of nodes.
    std::size_t size() const { return nodes_.size(); }
    bool contains(NodeId id) const { return id < nodes_.size(); }

    const std::string& name(NodeId id) const;
    /// The parent's id, or NoNode for a root.
    NodeId parent(NodeId id) const;
    /// Children in the order they were added (or re-parented).
    const std::vector<NodeId>& children(NodeId id) const;
    /// The roots in creation order.
    std::vector<NodeId> roots() const;

    /// The static local transform (used whenever the node has no animation).
    const mat4& parentFromLocal(NodeId id) const;
    void setParentFromLocal(NodeId id, const mat4& parentFromLocal);
    /// Replaces the static transform by animation(t); an empty function removes it.
    void setAnimation(NodeId id, LocalAnimation animation);
    bool isAnimated(NodeId id) const;
    /// The local transform at time timeSeconds: the animation's value, else the static one.
    mat4 parentFromLocalAt(NodeId id, double timeSeconds) const;

    /// Moves `id` to the end of newParent's children (NoNode makes it a root). A node cannot
    /// become its own descendant: that is a logic error and CHECK-fails.
    void setParent(NodeId id, NodeId newParent);
    /// True when `ancestor` is `id` or lies on the path from `id` to its root.
    bool isAncestorOrSelf(NodeId ancestor, NodeId id) const;

    /// worldFromLocal of one node at timeSeconds: the product of the local transforms from
    /// its root down to it (root's on the left).
    mat4 worldFromLocal(NodeId id, double timeSeconds = 0.0) const;

    /// Visits every node depth-first, pre-order (a parent before its children, children in
    /// order, roots in creation order), with its worldFromLocal at timeSeconds. Each local
    /// transform is evaluated once per call.
    void traverse(double timeSeconds,
                  const std::function<void(NodeId, const mat4& worldFromLocal)>& visit) const;
    /// worldFromLocal of every node at timeSeconds, indexed by NodeId.
    std::vector<mat4> worldFromLocalAll(double timeSeconds = 0.0) const;

  private:
    struct Node {
        std::string name;
        mat4 parentFromLocal;
        LocalAnimation animation;
        NodeId parent = NoNode;
        std::vector<NodeId> children;
    };
    const Node& node(NodeId id) const;
    Node& node(NodeId id);

    std::vector<Node> nodes_;
};

}  // namespace sgl
