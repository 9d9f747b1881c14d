#pragma once
// A small hand-written 4.x model that the error and edit tests vary one piece at a time.
#include <stdexcept>
#include <string>

#include "io/osim_reader.hpp"

namespace musco::test {

inline const char* const kTinyModel = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
<Model name="tiny">
  <Ground name="ground" />
  <gravity>0 -9.81 0</gravity>
  <BodySet>
    <objects>
      <Body name="a">
        <mass>1</mass>
        <mass_center>0 0 0</mass_center>
        <inertia>1 1 1 0 0 0</inertia>
        <WrapObjectSet>
          <objects>
            <WrapCylinder name="cyl">
              <radius>0.05</radius>
              <length>0.1</length>
            </WrapCylinder>
          </objects>
        </WrapObjectSet>
      </Body>
      <Body name="b">
        <mass>2</mass>
        <inertia>1 1 1 0 0 0</inertia>
      </Body>
    </objects>
  </BodySet>
  <JointSet>
    <objects>
      <PinJoint name="j1">
        <socket_parent_frame>/ground</socket_parent_frame>
        <socket_child_frame>a_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="q1">
            <default_value>0.5</default_value>
            <range>-1 1</range>
          </Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="a_offset">
            <socket_parent>/bodyset/a</socket_parent>
            <translation>0 0.1 0</translation>
          </PhysicalOffsetFrame>
        </frames>
      </PinJoint>
      <CustomJoint name="j2">
        <socket_parent_frame>/bodyset/a</socket_parent_frame>
        <socket_child_frame>/bodyset/b</socket_child_frame>
        <coordinates>
          <Coordinate name="q2" />
          <Coordinate name="q3" />
        </coordinates>
        <SpatialTransform>
          <TransformAxis name="rotation1">
            <coordinates>q2</coordinates>
            <axis>0 0 1</axis>
            <LinearFunction name="function">
              <coefficients>1 0</coefficients>
            </LinearFunction>
          </TransformAxis>
          <TransformAxis name="translation1">
            <coordinates>q2</coordinates>
            <axis>1 0 0</axis>
            <PolynomialFunction name="function">
              <coefficients>0.5 0 0.1</coefficients>
            </PolynomialFunction>
          </TransformAxis>
          <TransformAxis name="translation2">
            <coordinates>q3</coordinates>
            <axis>0 1 0</axis>
          </TransformAxis>
        </SpatialTransform>
      </CustomJoint>
    </objects>
  </JointSet>
  <ConstraintSet>
    <objects>
      <CoordinateCouplerConstraint name="couple">
        <coupled_coordinates_function>
          <SimmSpline>
            <x>-1 0 1</x>
            <y>-2 0 2</y>
          </SimmSpline>
        </coupled_coordinates_function>
        <independent_coordinate_names>q2</independent_coordinate_names>
        <dependent_coordinate_name>q3</dependent_coordinate_name>
      </CoordinateCouplerConstraint>
    </objects>
  </ConstraintSet>
  <ForceSet>
    <objects>
      <Millard2012EquilibriumMuscle name="m">
        <GeometryPath name="path">
          <PathPointSet>
            <objects>
              <PathPoint name="p1">
                <socket_parent_frame>/bodyset/a</socket_parent_frame>
                <location>0 0.2 0</location>
              </PathPoint>
              <ConditionalPathPoint name="p2">
                <socket_parent_frame>/bodyset/a</socket_parent_frame>
                <socket_coordinate>/jointset/j1/q1</socket_coordinate>
                <range>0 1</range>
              </ConditionalPathPoint>
              <PathPoint name="p3">
                <socket_parent_frame>/bodyset/b</socket_parent_frame>
              </PathPoint>
            </objects>
          </PathPointSet>
          <PathWrapSet>
            <objects>
              <PathWrap name="pathwrap">
                <wrap_object>cyl</wrap_object>
              </PathWrap>
            </objects>
          </PathWrapSet>
        </GeometryPath>
        <max_isometric_force>500</max_isometric_force>
      </Millard2012EquilibriumMuscle>
      <CoordinateActuator name="act1">
        <coordinate>q1</coordinate>
      </CoordinateActuator>
    </objects>
  </ForceSet>
</Model>
</OpenSimDocument>
)";

inline ModelSpec tinyModel() { return readOsimString(kTinyModel, "tiny.osim"); }

/// kTinyModel with the first occurrence of `from` replaced by `to` (which must exist).
inline std::string tinyWith(const std::string& from, const std::string& to) {
  std::string s = kTinyModel;
  const std::size_t p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("tinyWith: no '" + from + "'");
  return s.replace(p, from.size(), to);
}

/// 1-based line of the first occurrence of `needle` in `text`.
inline int lineOfText(const std::string& text, const std::string& needle) {
  const std::size_t p = text.find(needle);
  if (p == std::string::npos) throw std::logic_error("lineOfText: no '" + needle + "'");
  int line = 1;
  for (std::size_t i = 0; i < p; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

}  // namespace musco::test
