#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * Write a complete, documented parameter file for the collision of the
     * bodies @p body_names (`ice-impact --print-parameters --bodies a,b`):
     * every entry with its default and documentation, a subsection
     * 'Bodies/<name>' for each body, the contact interfaces between them
     * set, and the bodies placed apart and set on collision course, so that
     * the file runs as written and a user replaces shapes, materials and
     * placements (doc/running.md, "A file for several bodies"). Throws
     * InputError ('Bodies/Names') for names that cannot name bodies.
     */
    void
    write_parameter_template(std::ostream &out, const std::vector<std::string> &body_names);
  } // namespace Collision
} // namespace IceImpact
