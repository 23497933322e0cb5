// doc/parameters.prm is the generated parameter reference: it must equal
// what `ice-impact --print-parameters` writes now, so the documentation
// cannot fall behind the code. (Regenerate with
// `ice-impact --print-parameters doc/parameters.prm`.)

#include <ice_impact/application.h>

#include <fstream>
#include <sstream>

#include "tests.h"

int
main()
{
  dealii::ParameterHandler prm;
  IceImpact::declare_parameters(prm);
  std::ostringstream now;
  prm.print_parameters(now, dealii::ParameterHandler::PRM);

  std::ifstream      in(std::string(SOURCE_DIR) + "/../doc/parameters.prm");
  std::ostringstream committed;
  committed << in.rdbuf();
  testing::check(now.str() == committed.str(),
                 "doc/parameters.prm matches --print-parameters");
  return testing::finish();
}
