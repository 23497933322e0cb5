#pragma once

// time_history.csv of a run, read back by column name (doc/running.md,
// "What a run writes").

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace testing
{
  struct TimeHistory
  {
    std::map<std::string, unsigned int> column;
    std::vector<std::vector<double>>    rows;

    explicit TimeHistory(const std::string &filename)
    {
      std::ifstream in(filename);
      std::string   line, word;
      std::getline(in, line);
      std::istringstream header(line);
      for (unsigned int k = 0; std::getline(header, word, ','); ++k)
        column[word] = k;
      while (std::getline(in, line))
        {
          std::istringstream  words(line);
          std::vector<double> row;
          while (std::getline(words, word, ','))
            row.push_back(std::stod(word));
          rows.push_back(row);
        }
    }

    bool
    has(const std::string &name) const
    {
      return column.count(name) == 1;
    }

    /** Column @p name of @p row. */
    double
    operator()(const std::vector<double> &row, const std::string &name) const
    {
      return row.at(column.at(name));
    }
  };
} // namespace testing
