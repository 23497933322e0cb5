// Bad input (doc/running.md): 'nan' and 'inf' are refused in every numeric
// entry, with an error that names the entry. The entries are not listed
// here: they come from the declared parameters themselves (the annotated
// file that --print-parameters writes), so a new entry is covered the day
// it is declared. For every entry with a numeric pattern (Double, Integer,
// a list of them) or free text (numbers in lists, tables, node selectors,
// ...), the last number of its default (the whole value if it has none)
// is replaced by nan, then by inf, and the file is parsed in-process as
// both modes would (Collision::Run, MaterialPoint::Run: no mesh, no
// solver). An entry inside a plugin's subsection ('Shapes/block/Size') is
// tried with that plugin selected. Expected: deal.II's pattern check or an
// InputError that names the entry. The only entries allowed to accept
// 'nan' are names (of bodies, components, folders), where it is a word.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material_point/material_point_run.h>
#include <ice_impact/utilities/input_error.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <regex>
#include <set>
#include <sstream>

#include "tests.h"

using namespace IceImpact;
using testing::check;

namespace
{
  struct Entry
  {
    std::vector<std::string> path; // subsections, then the entry's name
    std::string              default_value, pattern;
  };

  // deal.II writes names with non-alphanumeric characters as _XX (hex).
  std::string
  demangle(const std::string &name)
  {
    std::string result;
    for (std::size_t i = 0; i < name.size(); ++i)
      if (name[i] == '_' && i + 2 < name.size() && std::isxdigit(name[i + 1]) &&
          std::isxdigit(name[i + 2]))
        {
          result += static_cast<char>(std::stoi(name.substr(i + 1, 2), nullptr, 16));
          i += 2;
        }
      else
        result += name[i];
    return result;
  }

  void
  collect(const boost::property_tree::ptree &tree,
          std::vector<std::string>          &path,
          std::vector<Entry>                &entries)
  {
    for (const auto &[name, child] : tree)
      {
        path.push_back(demangle(name));
        if (child.count("value") && child.count("pattern_description"))
          entries.push_back({path, child.get<std::string>("default_value"),
                             child.get<std::string>("pattern_description")});
        else
          collect(child, path, entries);
        path.pop_back();
      }
  }

  std::string
  joined(const std::vector<std::string> &path, const std::size_t n)
  {
    std::string s;
    for (std::size_t i = 0; i < n; ++i)
      s += (i > 0 ? "/" : "") + path[i];
    return s;
  }

  // The parameter-file text that sets entry @p path to @p value.
  std::string
  setting(const std::vector<std::string> &path, const std::string &value)
  {
    std::string text;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      text += "subsection " + path[i] + "\n";
    text += "set " + path.back() + " = " + value + "\n";
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      text += "end\n";
    return text;
  }

  // Settings that select the plugins whose subsections @p e lies in: a
  // selection entry of the parent or grandparent subsection that offers the
  // subsection's name ('Bodies/iceberg/Shape' for 'Bodies/iceberg/Shapes/block').
  std::string
  plugin_selections(const Entry &e, const std::vector<Entry> &all)
  {
    std::string text;
    for (std::size_t i = 1; i + 1 < e.path.size(); ++i)
      for (const Entry &selector : all)
        {
          const std::size_t n = selector.path.size() - 1;
          if ((n != i && n + 1 != i) || joined(selector.path, n) != joined(e.path, n) ||
              selector.pattern.find("Selection") == std::string::npos)
            continue;
          const std::regex option("[ |]" + e.path[i] + "[ |\\]]");
          if (std::regex_search(selector.pattern, option))
            text += setting(selector.path, e.path[i]);
        }
    return text;
  }

  bool
  numeric_or_text(const std::string &pattern)
  {
    return pattern.find("Double") != std::string::npos ||
           pattern.find("Integer") != std::string::npos ||
           pattern.find("Anything") != std::string::npos;
  }

  // @p value with its last number replaced by @p word (the last: a name
  // such as 'ISO 19906' may come first), or @p word if it has none.
  std::string
  spoiled(const std::string &value, const std::string &word)
  {
    const std::regex number("[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?");
    std::smatch      last;
    for (auto it = std::sregex_iterator(value.begin(), value.end(), number);
         it != std::sregex_iterator();
         ++it)
      last = *it;
    if (last.empty())
      return word;
    return value.substr(0, last.position(0)) + word +
           value.substr(last.position(0) + last.length(0));
  }

  // Parse @p text as both modes do; the error's message, '' if none.
  // @p named: whether the error names @p e.
  std::string
  parse(const std::string &text, const Entry &e, bool &named)
  {
    const std::string full = joined(e.path, e.path.size());
    named                  = false;
    try
      {
        dealii::ParameterHandler prm;
        read_parameters(prm, text, /*is_file=*/false);
        Collision::Run collision;
        collision.parse_parameters(prm);
        MaterialPoint::Run point;
        point.parse_parameters(prm);
        return "";
      }
    catch (const InputError &error)
      {
        named = error.entry_path() == full;
        return error.what();
      }
    catch (const dealii::ExceptionBase &error)
      {
        // The pattern check names the entry by its own name and the line.
        const std::string what = error.what();
        const auto        at   = what.find("for the entry named");
        named = at != std::string::npos &&
                what.find(" " + e.path.back() + "\n", at) != std::string::npos;
        return error.what();
      }
    catch (const std::exception &error)
      {
        return error.what();
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  dealii::ParameterHandler declared;
  declare_parameters(declared);
  std::stringstream json;
  declared.print_parameters(json, dealii::ParameterHandler::JSON);
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(json, tree);
  std::vector<Entry>       all;
  std::vector<std::string> path;
  collect(tree, path, all);

  // Free-text entries where 'nan' is a word: names and folders.
  const std::set<std::string> names = {"Bodies/Names",
                                       "Bodies/iceberg/Components",
                                       "Bodies/iceberg/Shapes/mesh file/Component data array",
                                       "Contact/single surface/Bodies",
                                       "Contact/two surface/Bodies",
                                       "Output/Directory",
                                       "Output/Structure response/Striking body"};

  bool clean = true;
  {
    bool              named = false;
    const std::string error = parse("", all.front(), named);
    check(error.empty(), "the default parameters parse in both modes" +
                           (error.empty() ? std::string() : ": " + error));
  }
  unsigned int n_tested = 0, n_refused = 0;
  for (const Entry &e : all)
    {
      if (!numeric_or_text(e.pattern))
        continue;
      const std::string full = joined(e.path, e.path.size());
      ++n_tested;
      for (const std::string word : {"nan", "inf"})
        {
          const std::string value = spoiled(e.default_value, word);
          bool              named = false;
          const std::string error =
            parse(plugin_selections(e, all) + setting(e.path, value), e, named);
          if (names.count(full) > 0)
            continue;
          if (!named)
            {
              clean = false;
              std::cerr << full << " = " << value << ": "
                        << (error.empty() ? "accepted" : "error not naming it: " + error)
                        << "\n";
            }
          else
            ++n_refused;
        }
    }
  std::cout << n_tested << " entries tried, " << n_refused << " refusals naming the entry\n";
  check(n_tested >= 90, "at least 90 numeric or free-text entries declared and tried");
  check(clean, "every one refuses nan and inf with an error naming it (names excepted)");
  return testing::finish();
}
