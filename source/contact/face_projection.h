#pragma once

// The closest point of a node on a contact face, shared by the penalty
// (node_to_surface.cc) and kinematic (kinematic_contact.cc) methods.

#include <ice_impact/contact/node_to_surface.h>

namespace IceImpact
{
  namespace Contact
  {
    /** Closest point on a face, its normal and the gap (see project()). */
    struct NodeToSurface::Projection
    {
      double N[4];
      double normal[3];
      double gap;
      bool   inside;
    };
  } // namespace Contact
} // namespace IceImpact
