#pragma once
// The generated IDL types (idl/fleetmap.idl, module fleetmap) and the map from each core
// message to its wire type and PubSubType. For shared/dds and the node adapters only: cores never
// include this header (they do no DDS; a CTest check enforces it).
#include "fleetmap/idl/fleetmap.h"
#include "fleetmap/idl/fleetmapPubSubTypes.h"
#include "shared/messages/messages.hpp"

namespace fleetmap::dds {

// IdlTraits<M>::Idl is the generated type that carries core message M on the wire, and
// IdlTraits<M>::PubSub its generated TopicDataType (serialisation, key, type name).
template <typename Message>
struct IdlTraits;

template <>
struct IdlTraits<messages::VisibilityRegion> {
  using Idl = ::fleetmap::VisibilityRegion;
  using PubSub = ::fleetmap::VisibilityRegionPubSubType;
};

template <>
struct IdlTraits<messages::RobotState> {
  using Idl = ::fleetmap::RobotState;
  using PubSub = ::fleetmap::RobotStatePubSubType;
};

template <>
struct IdlTraits<messages::GoalAssignment> {
  using Idl = ::fleetmap::GoalAssignment;
  using PubSub = ::fleetmap::GoalAssignmentPubSubType;
};

template <>
struct IdlTraits<messages::MapUpdate> {
  using Idl = ::fleetmap::MapUpdate;
  using PubSub = ::fleetmap::MapUpdatePubSubType;
};

template <>
struct IdlTraits<messages::PlannerStatus> {
  using Idl = ::fleetmap::PlannerStatus;
  using PubSub = ::fleetmap::PlannerStatusPubSubType;
};

}  // namespace fleetmap::dds
