#include <deal.II/base/exceptions.h>

#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace IceImpact
{
  namespace
  {
    // The subsection path of the ScopedSubsection objects alive now.
    std::vector<std::string> &
    current_path()
    {
      static thread_local std::vector<std::string> path;
      return path;
    }

    std::string
    trim(const std::string &s)
    {
      const auto begin = s.find_first_not_of(" \t\r\n");
      if (begin == std::string::npos)
        return "";
      const auto end = s.find_last_not_of(" \t\r\n");
      return s.substr(begin, end - begin + 1);
    }

    // ParameterHandler treats runs of white space in names as one blank.
    std::string
    normalize_name(const std::string &s)
    {
      std::string result;
      bool        blank = false;
      for (const char c : trim(s))
        {
          if (c == ' ' || c == '\t')
            blank = true;
          else
            {
              if (blank && !result.empty())
                result += ' ';
              blank = false;
              result += c;
            }
        }
      return result;
    }

    // True if all of @p text (but surrounding blanks) is one finite number.
    // std::stod reads "nan" and "inf" too, and they would pass every
    // range check below (a comparison with nan is false, so a
    // 'require(x > 0)' rejects it, but 'require(!(x > 0))' forms and the
    // many entries without a range check do not): refused here, once for
    // every entry. Values beyond the double range (1e400) make stod throw.
    bool
    to_number(const std::string &text, double &value)
    {
      const std::string t = trim(text);
      std::size_t       used = 0;
      try
        {
          value = std::stod(t, &used);
        }
      catch (const std::exception &)
        {
          return false;
        }
      return !t.empty() && used == t.size() && std::isfinite(value);
    }

    std::vector<std::string>
    split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      std::stringstream        in(path);
      std::string              part;
      while (std::getline(in, part, '/'))
        parts.push_back(normalize_name(part));
      return parts;
    }
  } // namespace


  InputError::InputError(const std::string &entry_path, const std::string &message)
    : std::runtime_error(entry_path.empty() ? message :
                                              "entry '" + entry_path + "': " + message)
    , path(entry_path)
    , text(message)
  {}


  ScopedSubsection::ScopedSubsection(dealii::ParameterHandler &prm,
                                     const std::string &       name)
    : prm(prm)
  {
    prm.enter_subsection(name);
    current_path().push_back(name);
  }


  ScopedSubsection::~ScopedSubsection()
  {
    current_path().pop_back();
    prm.leave_subsection();
  }


  std::string
  entry_path(const std::string &entry)
  {
    std::string path;
    for (const auto &section : current_path())
      path += section + "/";
    return path + entry;
  }


  void
  input_error(const std::string &entry, const std::string &message)
  {
    throw InputError(entry_path(entry), message);
  }


  unsigned int
  line_of_entry(const std::string &filename, const std::string &entry_path)
  {
    const std::vector<std::string> target = split_path(entry_path);
    if (target.empty())
      return 0;
    const std::vector<std::string> target_sections(target.begin(), target.end() - 1);

    std::ifstream            in(filename);
    std::string              line;
    std::vector<std::string> sections;
    unsigned int             line_number = 0;
    unsigned int             found       = 0;
    const std::regex         subsection_re("^\\s*subsection\\s+(.*)$");
    const std::regex         end_re("^\\s*end\\s*$");
    const std::regex         set_re("^\\s*set\\s+([^=]*)=.*$");
    while (std::getline(in, line))
      {
        ++line_number;
        const auto comment = line.find('#');
        if (comment != std::string::npos)
          line.erase(comment);
        std::smatch match;
        if (std::regex_match(line, match, subsection_re))
          sections.push_back(normalize_name(match[1]));
        else if (std::regex_match(line, end_re))
          {
            if (!sections.empty())
              sections.pop_back();
          }
        else if (std::regex_match(line, match, set_re) &&
                 sections == target_sections &&
                 normalize_name(match[1]) == target.back())
          found = line_number; // the last 'set' wins, as in ParameterHandler
      }
    return found;
  }


  namespace
  {
    /**
     * What line @p line_number of @p filename names: the subsection path
     * there and, on a 'set' or 'subsection' line, that entry or
     * subsection ("Bodies/plate/Material models/j2 steel/Yield stress");
     * @p depth is the number of enclosing subsections.
     */
    std::string
    path_at_line(const std::string &filename, const unsigned int line_number, unsigned int &depth)
    {
      std::ifstream            in(filename);
      std::string              line;
      std::vector<std::string> sections;
      const std::regex         subsection_re("^\\s*subsection\\s+(.*)$");
      const std::regex         end_re("^\\s*end\\s*$");
      const std::regex         set_re("^\\s*set\\s+([^=]*)=.*$");
      for (unsigned int n = 1; std::getline(in, line); ++n)
        {
          const auto comment = line.find('#');
          if (comment != std::string::npos)
            line.erase(comment);
          std::smatch match;
          std::string named;
          if (std::regex_match(line, match, subsection_re))
            named = normalize_name(match[1]);
          else if (std::regex_match(line, match, set_re))
            named = normalize_name(match[1]);
          if (n == line_number)
            {
              depth = sections.size();
              std::string path;
              for (const auto &section : sections)
                path += section + "/";
              return path + named;
            }
          if (std::regex_match(line, subsection_re))
            sections.push_back(named);
          else if (std::regex_match(line, end_re) && !sections.empty())
            sections.pop_back();
        }
      depth = 0;
      return "";
    }

    /** The value of the top-level 'set Mode' in @p filename ("collision" if none). */
    std::string
    mode_in_file(const std::string &filename)
    {
      std::ifstream     in(filename);
      std::string       line, mode = "collision";
      unsigned int      depth = 0;
      const std::regex  mode_re("^\\s*set\\s+Mode\\s*=\\s*(.*?)\\s*$");
      while (std::getline(in, line))
        {
          const auto comment = line.find('#');
          if (comment != std::string::npos)
            line.erase(comment);
          std::smatch match;
          if (std::regex_match(line, std::regex("^\\s*subsection\\s+.*$")))
            ++depth;
          else if (std::regex_match(line, std::regex("^\\s*end\\s*$")) && depth > 0)
            --depth;
          else if (depth == 0 && std::regex_match(line, match, mode_re))
            mode = match[1];
        }
      return mode;
    }

    /**
     * Where a top-level subsection of the layouts before several bodies
     * went, for @p mode; empty if @p name is none of them.
     */
    std::string
    moved_subsection(const std::string &name, const std::string &mode)
    {
      if (mode == "material point")
        return name == "Material models" || name == "Temperature profile" ?
                 "'Material point/" + name + "'" :
                 "";
      if (name == "Iceberg")
        return "'Bodies/<name>' (its entries 'Shape', 'Material model', 'Shapes'; one "
               "subsection per body of 'Bodies/Names', default 'iceberg')";
      for (const char *moved : {"Temperature profile", "Boundary conditions", "Material models",
                                "Shapes", "Placement", "Components"})
        if (name == moved)
          return "'Bodies/<name>/" + name + "' (one subsection per body of 'Bodies/Names', "
                 "default 'iceberg')";
      return "";
    }
  } // namespace


  std::string
  describe_input_error(const std::exception &error, const std::string &filename,
                       const std::string &mode)
  {
    std::ostringstream message;
    message << "error in parameter file '" << filename << "'";
    if (const auto *input = dynamic_cast<const InputError *>(&error))
      {
        if (!input->entry_path().empty())
          {
            const unsigned int line = line_of_entry(filename, input->entry_path());
            if (line > 0)
              message << ", line " << line;
            message << ", entry '" << input->entry_path() << "'";
          }
        message << ":\n  " << input->reason();
      }
    else if (const auto *deal = dynamic_cast<const dealii::ExceptionBase *>(&error))
      {
        // print_info() holds the useful part (file, line, entry, pattern)
        // without deal.II's banner about its own source location.
        std::ostringstream info;
        deal->print_info(info);
        const std::string text = trim(info.str());
        // deal.II names the line ("Line <n> of file <f>..."): name the
        // entry there by its full path, as the InputErrors do.
        std::smatch match;
        if (std::regex_search(text, match, std::regex("Line <([0-9]+)>")))
          {
            const unsigned int line = std::stoul(match[1]);
            unsigned int       depth = 0;
            const std::string  path  = path_at_line(filename, line, depth);
            message << ", line " << line;
            std::smatch missing;
            if (std::regex_search(text, missing,
                                  std::regex("There is no such subsection to be entered: (.*)$")))
              {
                const std::string name  = normalize_name(missing[1]);
                const std::string moved = depth == 0 ?
                                            moved_subsection(name, mode.empty() ? mode_in_file(filename) : mode) :
                                            "";
                message << ": there is no subsection '" << (path.empty() ? name : path) << "'";
                if (!moved.empty())
                  message << ".\n  The file has the layout of an earlier version: '" << name
                          << "' now goes into " << moved << "; see doc/running.md";
                return message.str();
              }
            if (!path.empty())
              message << ", entry '" << path << "'";
          }
        message << ":\n  " << text;
      }
    else
      message << ":\n  " << error.what();
    return message.str();
  }


  double
  parse_number(const std::string &text, const std::string &entry)
  {
    double value = 0;
    require(to_number(text, value), entry, "'" + trim(text) + "' is not a finite number");
    return value;
  }


  double
  get_number(const dealii::ParameterHandler &prm, const std::string &entry)
  {
    return parse_number(prm.get(entry), entry);
  }


  bool
  read_number(std::istream &in, double &value)
  {
    std::string token;
    if (in >> token && to_number(token, value))
      return true;
    in.setstate(std::ios::failbit);
    return false;
  }


  std::vector<double>
  parse_number_list(const std::string &text, const std::string &entry)
  {
    std::vector<double> values;
    std::stringstream   in(text);
    std::string         item;
    while (std::getline(in, item, ','))
      if (!trim(item).empty())
        values.push_back(parse_number(item, entry));
    return values;
  }


  std::vector<std::vector<double>>
  parse_number_table(const std::string &text,
                     const std::string &entry,
                     const unsigned int n_columns)
  {
    std::vector<std::vector<double>> rows;
    std::stringstream                row_stream(text);
    std::string                      row_text;
    while (std::getline(row_stream, row_text, ';'))
      {
        if (trim(row_text).empty())
          continue;
        for (char &c : row_text)
          if (c == ',')
            c = ' ';
        std::istringstream  in(row_text);
        std::vector<double> row;
        std::string         token;
        while (in >> token)
          {
            double value = 0;
            require(to_number(token, value),
                    entry,
                    "'" + token + "' in row " + std::to_string(rows.size() + 1) +
                      " is not a number");
            row.push_back(value);
          }
        const unsigned int expected =
          n_columns > 0 ? n_columns : (rows.empty() ? row.size() : rows[0].size());
        require(row.size() == expected,
                entry,
                "row " + std::to_string(rows.size() + 1) + " has " +
                  std::to_string(row.size()) + " numbers, expected " +
                  std::to_string(expected));
        rows.push_back(row);
      }
    return rows;
  }
} // namespace IceImpact
