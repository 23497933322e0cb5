#pragma once

#include <deal.II/base/parameter_handler.h>

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace IceImpact
{
  /**
   * Bad input: an entry of the parameter file that is out of range,
   * contradicts another one, or names something that does not exist.
   * Carries the full path of the entry ("Material models/tsai-wu ice/
   * Poisson's ratio") so that the message can name the parameter and, once
   * the input file is known, its line.
   */
  class InputError : public std::runtime_error
  {
  public:
    InputError(const std::string &entry_path, const std::string &message);

    /** Full path of the offending entry, '' if not tied to one entry. */
    const std::string &
    entry_path() const
    {
      return path;
    }

    /** The reason, without the entry path. */
    const std::string &
    reason() const
    {
      return text;
    }

  private:
    std::string path;
    std::string text;
  };

  /**
   * RAII enter/leave of a ParameterHandler subsection that also records the
   * path, so that errors raised while parsing inside it can name the full
   * entry path (ParameterHandler keeps its own path private).
   */
  class ScopedSubsection
  {
  public:
    ScopedSubsection(dealii::ParameterHandler &prm, const std::string &name);
    ~ScopedSubsection();
    ScopedSubsection(const ScopedSubsection &) = delete;
    ScopedSubsection &
    operator=(const ScopedSubsection &) = delete;

  private:
    dealii::ParameterHandler &prm;
  };

  /** Full path "a/b/entry" of @p entry in the current ScopedSubsection. */
  std::string
  entry_path(const std::string &entry);

  /** Throw an InputError about @p entry (in the current subsection). */
  [[noreturn]] void
  input_error(const std::string &entry, const std::string &message);

  /** Throw an InputError about @p entry unless @p condition holds. */
  inline void
  require(const bool condition, const std::string &entry, const std::string &message)
  {
    if (!condition)
      input_error(entry, message);
  }

  /**
   * Line number (1-based) of the 'set' statement for @p entry_path in
   * @p filename, following subsection/end nesting; 0 if the file does not
   * set it (the default value was used).
   */
  unsigned int
  line_of_entry(const std::string &filename, const std::string &entry_path);

  /**
   * Human-readable message for any exception raised while reading or
   * checking the input file @p filename: names the file, the line where it
   * can be found, and the parameter by its full path. A subsection of the
   * layout of an earlier version, at the top of the file, is named with
   * where it moved for the run's @p mode ("collision", "material point";
   * empty: the file's 'Mode').
   */
  std::string
  describe_input_error(const std::exception &error, const std::string &filename,
                       const std::string &mode = "");

  /**
   * The number in @p text (all of it, surrounding blanks allowed); an
   * InputError about @p entry otherwise. Every number of the input passes
   * through here (or read_number()), which refuses 'nan', 'inf' and values
   * beyond the double range: no entry has a meaning for them, and a nan
   * slips through range checks (every comparison with it is false).
   */
  double
  parse_number(const std::string &text, const std::string &entry);

  /**
   * The number of entry @p entry of the current subsection of @p prm,
   * through parse_number(): use it instead of ParameterHandler::get_double.
   */
  double
  get_number(const dealii::ParameterHandler &prm, const std::string &entry);

  /**
   * Read the next blank-separated token of @p in as a finite number (see
   * parse_number()); if it is none, set @p in's failbit and return false.
   * For entries that mix words and numbers ("box 0 0 0 1 1 1").
   */
  bool
  read_number(std::istream &in, double &value);

  /** Comma-separated numbers, e.g. "-1, -16"; errors name @p entry. */
  std::vector<double>
  parse_number_list(const std::string &text, const std::string &entry);

  /**
   * Parse @p text as rows separated by ';' of numbers separated by ',' or
   * white space. Each row must have @p n_columns numbers (0: any, but the
   * same in every row). Errors name @p entry.
   */
  std::vector<std::vector<double>>
  parse_number_table(const std::string &text,
                     const std::string &entry,
                     const unsigned int n_columns);
} // namespace IceImpact
