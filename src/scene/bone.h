// SPDX-License-Identifier: MIT
// The A3 (WWU CSCI 480 / Jarosz CS 77) Task 4 skeleton: Bone with a revolute joint, a
// Skeleton that chains bone poses through their parents, the four-bone leg, and the A3
// Slider's integer value rules. Angles are in DEGREES, as A3's SimpleMatrix uses them.
// Space names: a bone's "pose" is figureFromBone (the figure's model space, which the A3
// task treats as world); its "model" matrix is figureFromUnitCube (the ±1 wire cube scaled to
// the bone's half-extents). Used by the A3 task 4 scene and its tests.
// @see shared/reference/seed-systems.md §3.3, §3.6 (Task 4), §4 item 16
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "math/mat.h"
#include "math/vec.h"

namespace sgl {

/// One A3 bone. All vectors are in the parent bone's space (the figure's space for a root).
struct Bone {
    /// Index of the parent bone in its Skeleton, or NoParent.
    int parent = -1;
    /// Offset of this bone's origin from the parent's origin (parent-bone units).
    vec3 position{0.0f};
    /// Half-extents of the drawn cube (the unit wire cube spans -1..1 on each axis).
    vec3 scale{1.0f};
    /// Point the joint rotates about, in this bone's space before the rotation (i.e. relative
    /// to `position`).
    vec3 jointLocation{0.0f};
    /// Joint axis (any nonzero length), in the same space as jointLocation.
    vec3 jointAxis{1.0f, 0.0f, 0.0f};
    /// Joint angle in degrees, right-hand rule about jointAxis. Starts at 0, as in A3.
    float jointAngleDegrees = 0.0f;

    static constexpr int NoParent = -1;

    /// A3's Bone.setJointAngle: angle in degrees.
    void setJointAngle(float angleDegrees) { jointAngleDegrees = angleDegrees; }
    /// parentFromBone: T(position) * T(jointLocation) * R(jointAxis, jointAngle) *
    /// T(-jointLocation), i.e. translate, then rotate about the joint (no scale).
    mat4 parentFromBone() const;
};

/// Bones in an array, parents before children (A3 keeps them in `this.bones`).
class Skeleton {
  public:
    /// Appends a bone; its parent must be NoParent or an index already added. Returns its
    /// index.
    int addBone(const Bone& bone);
    int size() const { return int(bones_.size()); }
    const Bone& bone(int index) const;
    Bone& bone(int index);
    /// A3's Task4.setJointAngle(boneIndex, angle): angle in degrees.
    void setJointAngle(int boneIndex, float angleDegrees);

    /// A3's computePoseMatrix: figureFromBone = parentPose * parentFromBone (no scale), the
    /// parent's pose omitted for a root.
    mat4 computePoseMatrix(int boneIndex) const;
    /// A3's computeModelMatrix: figureFromUnitCube = pose * S(scale).
    mat4 computeModelMatrix(int boneIndex) const;
    /// All poses (or model matrices) in one pass, by bone index.
    std::vector<mat4> computePoseMatrices() const;
    std::vector<mat4> computeModelMatrices() const;

  private:
    std::vector<Bone> bones_;
};

/// The Task 4 bones, in A3's order (also their slider-to-bone indices).
enum class Task4Bone : int { Hip = 0, LeftThigh = 1, LeftShin = 2, LeftFoot = 3 };
constexpr int Task4BoneCount = 4;

/// The Task 4 leg as A3 builds it (position / scale / jointLocation / jointAxis):
///   hip       (root)   (0, 1.5, 0)    (0.5, 0.3, 0.2)   (0, 0, 0)       +y
///   leftThigh (hip)    (0.5, -1.1, 0.1) (0.1, 0.7, 0.1) (0, 0.7, 0)     +x
///   leftShin  (thigh)  (0, -1.5, 0)   (0.1, 0.7, 0.1)   (0, 0.7, 0)     +x
///   leftFoot  (shin)   (0, -0.9, 0.2) (0.15, 0.1, 0.3)  (0, 0.1, -0.25) +x
/// All joint angles 0.
Skeleton makeTask4Skeleton();

/// The A3 uiUtil Slider's value logic (no UI): integer values in [min, max]. setValue
/// clamps and, when the value changes, calls the callback (if any) with the new value. The
/// constructor sets the initial value through setPosition, so the callback of a slider built
/// with one fires once at creation, as in A3.
class Slider {
  public:
    using Callback = std::function<void(int value)>;
    /// min <= max required. `initial` is placed with setPosition((initial - min) / (max - min)),
    /// as A3 does (min when max == min).
    Slider(int min, int max, int initial, Callback callback = {});

    int min() const { return min_; }
    int max() const { return max_; }
    int value() const { return value_; }
    /// Clamps v to [min, max]; if that differs from the current value, stores it and calls
    /// the callback. Returns whether the value changed.
    bool setValue(int v);
    /// A3's setPosition: setValue(floor(min + fraction * (max - min))) in double precision,
    /// fraction being the handle position along the track (0 = left end, 1 = right end; values
    /// outside are clamped by setValue).
    bool setPosition(double fraction);
    /// The handle position as A3 draws it: floor(100 (value - min) / (max - min)) clamped to
    /// [0, 100], in percent of the track.
    int percentage() const;

  private:
    int min_, max_;
    int value_ = 0;
    bool hasValue_ = false;  ///< false until the first setValue (A3's value starts undefined)
    Callback callback_;
};

/// One of the Task 4 sliders: its label prefix, integer range, initial value and the bone
/// whose joint angle (degrees) it drives.
struct SliderDef {
    std::string_view label;
    int min, max, initial;
    int boneIndex;
};

/// The four Task 4 sliders in page order.
constexpr std::array<SliderDef, 4> Task4Sliders = {{
    {"Hip rotation", -90, 90, 0, int(Task4Bone::Hip)},
    {"Hip angle", -160, 20, 0, int(Task4Bone::LeftThigh)},
    {"Knee angle", 0, 160, 0, int(Task4Bone::LeftShin)},
    {"Ankle angle", -30, 90, 0, int(Task4Bone::LeftFoot)},
}};

/// The label text A3's slider callback sets: "<label>: <value> deg", e.g. "Knee angle: 90 deg".
std::string sliderLabelText(const SliderDef& def, int value);

/// Task 4's skeleton with its four sliders: moving a slider sets its bone's joint angle to the
/// slider's (clamped, integer) value, in degrees.
class Task4Rig {
  public:
    Task4Rig();
    const Skeleton& skeleton() const { return skeleton_; }
    const Slider& slider(int sliderIndex) const;
    /// Sets slider sliderIndex to v (clamped) and its bone's angle to the result. Returns the
    /// slider's new value.
    int setSliderValue(int sliderIndex, int v);
    /// The same through the handle position (fraction of the track, A3's setPosition).
    int setSliderPosition(int sliderIndex, double fraction);
    /// The current label text of slider sliderIndex.
    std::string sliderLabel(int sliderIndex) const;

  private:
    void syncBone(int sliderIndex);

    Skeleton skeleton_;
    std::vector<Slider> sliders_;
};

}  // namespace sgl
