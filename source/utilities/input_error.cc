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


  std::string
  describe_input_error(const std::exception &error, const std::string &filename)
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
        message << ":\n  " << trim(info.str());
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
