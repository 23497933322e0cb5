// Checkpoint and restart of the explicit solver (doc/running.md,
// "Checkpoint and restart"). The mesh is never refined, so it is the one
// the parameter file describes; what a checkpoint holds of it is, per cell
// in the order of the partition, its erosion flag, its element's
// record and the values of its 8 nodes (one fixed-size record each, in one
// file written and read with MPI-IO: any number of ranks reads its part)
// and how many cells each rank owned. The scalars go to a text file, with
// every rank's share of the summed accumulators, so that on the same
// number of ranks each rank gets back exactly what it had and the run
// continues bit for bit.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/checkpoint.h>
#include <ice_impact/solver/cell_transfer.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/warnings.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;
    namespace fs = std::filesystem;

    namespace
    {
      constexpr int          format_version = 2;

      /** Exact text of a double (17 significant digits round-trip). */
      std::string
      exact(const double x)
      {
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.17g", x);
        return buffer;
      }

      void
      write_row(std::ostream &out, const std::string &key, const std::vector<double> &values)
      {
        out << key << ' ' << values.size();
        for (const double v : values)
          out << ' ' << exact(v);
        out << '\n';
      }

      /** The scalars file: "key n v1 ... vn" lines, then the caller's text. */
      struct ScalarFile
      {
        std::map<std::string, std::vector<double>> rows;
        std::string                                caller;

        static ScalarFile
        read(const std::string &filename)
        {
          std::ifstream in(filename);
          AssertThrow(in, ExcMessage("cannot read the checkpoint file '" + filename + "'"));
          ScalarFile  file;
          std::string line;
          while (std::getline(in, line) && line != "caller")
            {
              if (line.empty() || line[0] == '#')
                continue;
              std::istringstream words(line);
              std::string        key;
              std::size_t        n = 0;
              words >> key >> n;
              std::vector<double> values(n);
              for (double &v : values)
                {
                  std::string word;
                  words >> word;
                  v = std::strtod(word.c_str(), nullptr);
                }
              AssertThrow(words, ExcMessage("the checkpoint file '" + filename +
                                            "' is damaged near '" + key + "'"));
              file.rows[key] = values;
            }
          file.caller.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
          return file;
        }

        const std::vector<double> &
        operator[](const std::string &key) const
        {
          const auto found = rows.find(key);
          AssertThrow(found != rows.end(), ExcMessage("the checkpoint has no entry '" + key + "'"));
          return found->second;
        }

        double
        value(const std::string &key) const
        {
          AssertThrow((*this)[key].size() == 1, ExcMessage("bad checkpoint entry '" + key + "'"));
          return (*this)[key][0];
        }
      };

      /**
       * Write (@p mode with MPI_MODE_WRONLY) or read @p n records of @p size
       * bytes at record @p first of @p filename, collectively.
       */
      void
      transfer_records(const MPI_Comm communicator, const std::string &filename, const int mode,
                       const unsigned int first, const unsigned int n, const std::size_t size,
                       char *bytes)
      {
        MPI_File file;
        int      error = MPI_File_open(communicator, filename.c_str(), mode, MPI_INFO_NULL, &file);
        AssertThrow(error == MPI_SUCCESS, ExcMessage("cannot open '" + filename + "'"));
        MPI_Datatype record;
        MPI_Type_contiguous(size, MPI_BYTE, &record);
        MPI_Type_commit(&record);
        const MPI_Offset offset = static_cast<MPI_Offset>(n > 0 ? first : 0) * size;
        if (mode & MPI_MODE_WRONLY)
          error = MPI_File_write_at_all(file, offset, bytes, n, record, MPI_STATUS_IGNORE);
        else
          error = MPI_File_read_at_all(file, offset, bytes, n, record, MPI_STATUS_IGNORE);
        if (error == MPI_SUCCESS && (mode & MPI_MODE_WRONLY))
          error = MPI_File_sync(file);
        MPI_Type_free(&record);
        MPI_File_close(&file);
        AssertThrow(error == MPI_SUCCESS, ExcMessage("cannot " +
                                                     std::string(mode & MPI_MODE_WRONLY ? "write" : "read") +
                                                     " '" + filename + "'"));
      }

      /** fsync a file or folder (a checkpoint is only complete once on disk). */
      void
      sync(const fs::path &path)
      {
        const int fd = ::open(path.c_str(), O_RDONLY);
        AssertThrow(fd >= 0, ExcMessage("cannot open '" + path.string() + "' to sync it"));
        const int result = ::fsync(fd);
        ::close(fd);
        AssertThrow(result == 0, ExcMessage("cannot sync '" + path.string() + "' to disk"));
      }
    } // namespace


    void
    CheckpointSettings::declare_parameters(ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Checkpoint");
      prm.declare_entry("Interval", "30 wall minutes", Patterns::Anything(),
                        "How often the run writes a checkpoint to <Output/Directory>/"
                        "checkpoint/, from which 'ice-impact --resume <Output/Directory>' "
                        "continues: 'N steps', 'N wall seconds', 'N wall minutes' or 'N "
                        "wall hours'; 0: never (a failed or interrupted run still writes "
                        "one). Default 30 wall minutes: a checkpoint costs about as much "
                        "as a few steps, and a lost half hour is cheap to redo.");
    }


    void
    CheckpointSettings::parse_parameters(ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Checkpoint");
      const std::string      text = prm.get("Interval");
      std::istringstream     words(text);
      std::string            unit_word, rest;
      words >> interval;
      require(!words.fail() && interval >= 0, "Interval",
              "must be a number >= 0 followed by 'steps', 'wall seconds', 'wall minutes' or "
              "'wall hours', got '" + text + "'");
      std::getline(words, rest);
      rest.erase(0, rest.find_first_not_of(" \t"));
      rest.erase(rest.find_last_not_of(" \t") + 1);
      if (interval == 0 && rest.empty())
        unit = Unit::off;
      else if (rest == "steps" || rest == "step")
        {
          unit = Unit::steps;
          require(interval == std::floor(interval), "Interval", "a number of steps must be whole");
        }
      else if (rest == "wall seconds" || rest == "wall minutes" || rest == "wall hours")
        {
          unit = Unit::wall_seconds;
          interval *= rest == "wall hours" ? 3600 : rest == "wall minutes" ? 60 : 1;
        }
      else
        input_error("Interval", "unknown unit '" + rest +
                                  "'; use 'steps', 'wall seconds', 'wall minutes' or 'wall hours'");
      if (interval == 0)
        unit = Unit::off;
    }


    namespace
    {
      /**
       * This rank's cell records into DIR/cells.data (collective): each cell's
       * kind, element and the values of @p nodal_fields at its vertices, at
       * its position in the partition; returns how many.
       */
      unsigned int
      write_cell_records(const std::string &directory, const DistributedMesh &mesh, const ElementArrays &elements,
                         const std::vector<DistributedMesh::CellIterator> &element_cells,
                         const std::vector<VectorType *> &                 nodal_fields)
      {
        std::vector<VectorType>   fields = CellTransfer::with_owners_ghosts(nodal_fields);
        std::vector<VectorType *> ghosted;
        for (VectorType &field : fields)
          ghosted.push_back(&field);
        const unsigned int n_values = 3 * fields.size();
        const CellRecord   layout(elements.history_stride, elements.max_points, n_values);
        const std::size_t  size = layout.size();
        std::vector<int>   element_of(mesh.triangulation.n_active_cells(), -1);
        for (unsigned int e = 0; e < elements.size(); ++e)
          element_of[element_cells[e]->active_cell_index()] = e;

        const auto         range = mesh.owned_positions();
        const unsigned int first = range.first, owned_cells = range.second;
        std::vector<char>                    bytes(owned_cells * size, 0);
        std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const int e = element_of[cell->active_cell_index()];
              AssertThrow(mesh.position(cell) - first < owned_cells, ExcInternalError());
              char *record = &bytes[(mesh.position(cell) - first) * size];
              // A departed cell keeps its DoFs until compaction. Its nodal
              // values are written too: a node may be owned by this rank
              // through departed cells only, while another rank's element
              // uses it as a ghost, and on resume the owner's value is the
              // one every rank gets.
              if (e < 0)
                {
                  layout.write(record, cell->active_fe_index() == mesh.active_fe ? CellRecord::departed : CellRecord::empty);
                  if (CellRecord::kind(record) == CellRecord::empty)
                    continue;
                }
              else
                {
                  const ElementArrays::Record element = elements.record(e);
                  layout.write(record, CellRecord::element, &element);
                }
              CellTransfer::write_nodal_values(cell, ghosted, dofs, layout.nodal_values(record));
            }
        transfer_records(mesh.communicator, directory + "/cells.data", MPI_MODE_CREATE | MPI_MODE_WRONLY, first,
                         owned_cells, size, bytes.data());
        return owned_cells;
      }

      /**
       * This rank's shares of the summed accumulators (the energy terms, the
       * erosion ledger's), then each interface's local state; each
       * interface's global state to @p interface_global.
       */
      std::vector<double>
      rank_shares(EnergyAccount &energy, const ErosionLedger &erosion, const ContactInterfaces &contacts,
                  std::vector<std::vector<double>> &interface_global, std::vector<double> &interface_local_sizes)
      {
        // restore_rank_shares() reads them in this order.
        std::vector<double> local;
        for (const double *x : energy.terms())
          local.push_back(*x);
        erosion.save_shares(local);
        contacts.save_states(interface_global, local, interface_local_sizes);
        return local;
      }


      /** The inverse of rank_shares(); the interfaces set up on @p view first. */
      void
      restore_rank_shares(EnergyAccount &energy, ErosionLedger &erosion, ContactInterfaces &contacts,
                          const Contact::SolverView &view, const std::vector<double> &local,
                          const std::vector<std::vector<double>> &interface_global,
                          const std::vector<double> &             interface_local_sizes)
      {
        unsigned int i = 0;
        for (double *x : energy.terms())
          *x = local.at(i++);
        erosion.restore_shares(local, i);
        contacts.load_states(view, interface_global, local, i, interface_local_sizes);
      }
    } // namespace


    void
    ExplicitSolver::save_checkpoint(const std::string &directory, const std::string &caller_state)
    {
      const unsigned int owned_cells = write_cell_records(directory, mesh, elements, element_cells, nodal_fields());
      std::vector<std::vector<double>> interface_global;
      std::vector<double>              interface_local_sizes;
      const auto all_local = Utilities::MPI::gather(
        communicator, rank_shares(energy, erosion, contacts, interface_global, interface_local_sizes), 0);
      const auto all_cells = Utilities::MPI::gather(communicator, owned_cells, 0);
      if (Utilities::MPI::this_mpi_process(communicator) != 0)
        return;

      std::ofstream out(directory + "/solver.txt");
      out << "# IceImpact checkpoint: key, number of values, values; then the run's state\n";
      write_row(out, "format", {double(format_version)});
      write_row(out, "ranks", {double(all_local.size())});
      std::vector<double> cells(all_cells.begin(), all_cells.end());
      write_row(out, "cells_per_rank", cells);
      write_row(out, "record_size", {double(CellRecord(elements.history_stride, elements.max_points, 3 * nodal_fields().size()).size())});
      write_row(out, "history_stride", {double(elements.history_stride)});
      write_row(out, "max_points", {double(elements.max_points)});
      write_row(out, "nodal_fields", {double(nodal_fields().size())});
      write_row(out, "parts", {double(parts.size())});
      write_row(out, "interfaces", {double(contacts.size())});
      write_row(out, "time", {current_time});
      write_row(out, "time_step", {dt});
      write_row(out, "safety_factor", {time.safety_factor});
      write_row(out, "step", {double(step_number)});
      write_row(out, "steps_since_dt_update", {double(steps_since_dt_update)});
      if (subcycling.enabled())
        write_row(out, "subcycling", subcycling.state());
      for (const auto &[name, value] : erosion.scalars())
        write_row(out, name, {value});
      for (unsigned int k = 0; k < contacts.size(); ++k)
        write_row(out, "interface_" + std::to_string(k), interface_global[k]);
      write_row(out, "interface_local_sizes", interface_local_sizes);
      for (unsigned int r = 0; r < all_local.size(); ++r)
        write_row(out, "local_" + std::to_string(r), all_local[r]);
      out << "caller\n" << caller_state;
      out.close();
      AssertThrow(out, ExcMessage("cannot write '" + directory + "/solver.txt'"));
    }


    std::string
    ExplicitSolver::resume(const std::string &directory)
    {
      const ScalarFile   file    = ScalarFile::read(directory + "/solver.txt");
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
      const unsigned int rank    = Utilities::MPI::this_mpi_process(communicator);
      AssertThrow(file.value("format") == format_version,
                  ExcMessage("the checkpoint in '" + directory + "' was written by another "
                             "version of IceImpact (format " + exact(file.value("format")) + ")"));
      const auto mismatch = [&](const std::string &what) {
        return ExcMessage("the checkpoint in '" + directory + "' does not fit the parameter "
                          "file: " + what + " differs; resume with the parameters of the run "
                          "that wrote it (its parameters.prm)");
      };
      AssertThrow(file.value("parts") == parts.size(), mismatch("the number of body components"));
      AssertThrow(file.value("interfaces") == contacts.size(), mismatch("the list of contact interfaces"));
      AssertThrow(file.value("nodal_fields") == nodal_fields().size(), mismatch("the nodal fields"));
      const unsigned int stride = file.value("history_stride");
      const unsigned int points = file.value("max_points");
      AssertThrow(file.value("record_size") == CellRecord(stride, points, 3 * nodal_fields().size()).size(),
                  mismatch("the size of the element history"));

      // On the same number of ranks each rank gets back the cells it had
      // (the partition follows the erosion); otherwise the cut by weights.
      const unsigned int        saved_ranks = file.value("ranks");
      const auto &              counts      = file["cells_per_rank"];
      std::vector<unsigned int> cells_per_rank;
      if (saved_ranks == n_ranks)
        cells_per_rank.assign(counts.begin(), counts.end());
      const double n_cells = std::accumulate(counts.begin(), counts.end(), 0.);
      mesh.create(bodies, [this](const unsigned int part) { return part_weight(part); }, cells_per_rank);
      AssertThrow(mesh.cell_position.size() == n_cells, mismatch("the mesh"));
      release_body_meshes();
      read_cell_records(directory, stride, points);

      // On the same number of ranks each rank takes back its own shares;
      // otherwise rank 0 takes the sums (the totals are what matter).
      std::vector<double> local;
      if (saved_ranks == n_ranks)
        local = file["local_" + std::to_string(rank)];
      else
        {
          local = file["local_0"];
          for (unsigned int r = 1; r < saved_ranks; ++r)
            {
              const auto &row = file["local_" + std::to_string(r)];
              AssertThrow(row.size() == local.size(), mismatch("the saved rank data"));
              for (unsigned int i = 0; i < local.size(); ++i)
                local[i] += row[i];
            }
          if (rank != 0)
            std::fill(local.begin(), local.end(), 0.);
        }
      std::vector<std::vector<double>> interface_global;
      for (unsigned int k = 0; k < contacts.size(); ++k)
        interface_global.push_back(file["interface_" + std::to_string(k)]);
      restore_rank_shares(energy, erosion, contacts, contact_view(), local, interface_global,
                          file["interface_local_sizes"]);

      current_time          = file.value("time");
      dt                    = file.value("time_step");
      step_number           = file.value("step");
      steps_since_dt_update = file.value("steps_since_dt_update");
      if (subcycling.enabled())
        subcycling.load_state(file["subcycling"]);
      erosion.restore_scalars([&](const std::string &name) { return file.value(name); });
      // The pressure faces' forces of the last step, for the trapezoidal
      // work of the next: they were computed from the state just restored,
      // so computing them again gives the same bits.
      loads.set_pressure_forces(bodies, nodal, current_time);
      // A resume after a failure may ask for a smaller step.
      if (time.fixed_time_step > 0)
        dt = time.fixed_time_step;
      else if (time.safety_factor < file.value("safety_factor"))
        dt *= time.safety_factor / file.value("safety_factor");
      return file.caller;
    }


    void
    ExplicitSolver::read_cell_records(const std::string &directory, const unsigned int stride,
                                      const unsigned int points)
    {
      const std::vector<VectorType *> fields   = nodal_fields();
      const unsigned int              n_values = 3 * fields.size();
      const CellRecord                layout(stride, points, n_values);
      const std::size_t               size = layout.size();
      const auto         range = mesh.owned_positions();
      const unsigned int first = range.first, owned_cells = range.second;
      std::vector<char> bytes(owned_cells * size);
      transfer_records(communicator, directory + "/cells.data", MPI_MODE_RDONLY, first, owned_cells, size,
                       bytes.data());
      const auto record_of = [&](const auto &cell) { return &bytes[(mesh.position(cell) - first) * size]; };
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          cell->set_active_fe_index(CellRecord::kind(record_of(cell)) != CellRecord::empty ? mesh.active_fe : mesh.eroded_fe);
      distribute_and_build();

      // Departed cells keep their DoFs, as in the run that wrote the
      // checkpoint, so that the next compaction comes at the same step.
      unsigned int departed = 0;
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            mesh.has_element[cell->active_cell_index()] = CellRecord::kind(record_of(cell)) == CellRecord::element;
            departed += CellRecord::kind(record_of(cell)) == CellRecord::departed;
          }
      mesh.exchange_element_flags();
      erosion.set_departed_cells(Utilities::MPI::sum(departed, communicator));
      ElementArrays previous;
      previous.history_stride = stride;
      previous.max_points     = points;
      std::vector<int> previous_index(mesh.triangulation.n_active_cells(), -1);
      CellTransfer::restore_from_records(mesh, layout, record_of, fields, previous, previous_index);
      build_elements(&previous, previous_index);
      build_nodal_data();
    }


    std::uintmax_t
    write_checkpoint(ExplicitSolver &solver, const std::string &output_directory,
                     const std::string &caller_state)
    {
      const MPI_Comm communicator = solver.get_communicator();
      const bool     root         = Utilities::MPI::this_mpi_process(communicator) == 0;
      const fs::path output(output_directory);
      const fs::path temporary = output / "checkpoint.tmp", current = output / "checkpoint",
                     old = output / "checkpoint.old";
      if (root)
        {
          fs::remove_all(temporary);
          fs::create_directories(temporary);
        }
      MPI_Barrier(communicator);
      solver.save_checkpoint(temporary.string(), caller_state);
      MPI_Barrier(communicator);
      std::uintmax_t bytes = 0;
      if (root)
        {
          for (const auto &entry : fs::directory_iterator(temporary))
            {
              sync(entry.path());
              bytes += fs::file_size(entry.path());
            }
          sync(temporary);
          // checkpoint -> checkpoint.old, checkpoint.tmp -> checkpoint: at
          // every moment one of them is complete (find_checkpoint()).
          if (fs::exists(current))
            {
              fs::remove_all(old);
              fs::rename(current, old);
            }
          fs::rename(temporary, current);
          sync(output);
          fs::remove_all(old);
        }
      MPI_Barrier(communicator);
      return Utilities::MPI::broadcast(communicator, bytes, 0);
    }


    std::string
    find_checkpoint(const std::string &output_directory)
    {
      for (const char *name : {"checkpoint", "checkpoint.old"})
        {
          const fs::path folder = fs::path(output_directory) / name;
          if (fs::exists(folder / "solver.txt"))
            return folder.string();
        }
      return "";
    }
  } // namespace Solver
} // namespace IceImpact
