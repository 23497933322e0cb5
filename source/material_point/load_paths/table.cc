#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /**
     * Any mixed path: segments "steps control v1 ... v6" with control six
     * letters e/s (strain/stress per Voigt component xx yy zz yz xz xy) and
     * the change of each component over the segment. Inline or from a file
     * with one segment per line ('#' starts a comment).
     */
    class Table : public LoadPath
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Segments", "100 esssss -0.005 0 0 0 0 0; 100 esssss 0.005 0 0 0 0 0",
                          dealii::Patterns::Anything(),
                          "Segments separated by ';': 'steps control dxx dyy dzz dyz "
                          "dxz dxy', control six letters 'e' (strain) or 's' (stress "
                          "[Pa]). The default loads and unloads in uniaxial stress.");
        prm.declare_entry("File", "", dealii::Patterns::Anything(),
                          "If not empty, read the segments from this file instead, one "
                          "per line (relative to the working directory).");
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        const std::string file = prm.get("File");
        if (file.empty())
          {
            list = parse_segments(prm.get("Segments"), "Segments");
            return;
          }
        require(std::filesystem::exists(file), "File", "cannot find file '" + file + "'");
        std::ifstream      in(file);
        std::ostringstream joined;
        std::string        line;
        while (std::getline(in, line))
          joined << line.substr(0, line.find('#')) << ';';
        list = parse_segments(joined.str(), "File");
      }
      std::vector<PathSegment>
      segments() const override
      {
        return list;
      }

    private:
      std::vector<PathSegment> list;
    };
  } // namespace MaterialPoint
} // namespace IceImpact

ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::Table,
                              "table",
                              "arbitrary mixed stress/strain segments")
