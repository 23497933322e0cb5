#include <deal.II/base/mpi.h>

#include <ice_impact/collision/collision_run.h>
#include <ice_impact/collision/remaining_time.h>
#include <ice_impact/utilities/input_error.h>

#include "run_state.h"

#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace IceImpact
{
  namespace Collision
  {
    using namespace dealii;

    namespace
    {
      std::string
      hms(const double seconds)
      {
        const long         s = std::lround(std::max(0., seconds));
        std::ostringstream out;
        out << std::setfill('0') << std::setw(2) << s / 3600 << ':' << std::setw(2) << (s / 60) % 60
            << ':' << std::setw(2) << s % 60;
        return out.str();
      }

      volatile std::sig_atomic_t stop_signal = 0;

      void
      remember_signal(const int signal)
      {
        stop_signal = signal;
      }

      /**
       * While it exists, SIGINT and SIGTERM only set a flag that the time
       * loop checks once per step (doc/running.md, "When a run fails").
       */
      class StopSignals
      {
      public:
        StopSignals()
        {
          stop_signal = 0;
          old_interrupt = std::signal(SIGINT, remember_signal);
          old_terminate = std::signal(SIGTERM, remember_signal);
        }
        ~StopSignals()
        {
          std::signal(SIGINT, old_interrupt);
          std::signal(SIGTERM, old_terminate);
        }
        StopSignals(const StopSignals &) = delete;
        StopSignals &
        operator=(const StopSignals &) = delete;

        int
        received() const
        {
          return stop_signal;
        }

      private:
        void (*old_interrupt)(int);
        void (*old_terminate)(int);
      };
    } // namespace


    /**
     * One execution of a Run: its solver, postprocessors, output files and
     * counters, from setup (or resume) to the summary. The steps of
     * Run::execute() are its methods, in the order they happen.
     */
    class RunSession
    {
    public:
      RunSession(const Run &run, std::ostream &out, const MPI_Comm communicator, const bool resume);

      /** The time loop, the last row and snapshots, the summary. */
      void
      run();

    private:
      void
      resume_from_checkpoint();
      void
      start_new_run();
      void
      print_setup() const;
      void
      open_time_history();
      void
      record();
      void
      write_every_series();
      void
      write_due_series();
      /** A stop signal or a checkpoint interval: one collective decision per step. */
      void
      checkpoint_if_due();
      void
      checkpoint_now();
      void
      print_progress();
      /** After an instability: the failed and the last good state written (the caller rethrows). */
      void
      keep_last_good_state(const Solver::InstabilityError &error);
      void
      write_summary() const;

      double
      wall() const
      {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      }

      const Run &                             scenario;
      std::ostream &                          out;
      const MPI_Comm                          communicator;
      const bool                              resuming;
      const bool                              root;
      const std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
      /** The run's own counters, stored with each checkpoint. */
      RunState                                state;
      /** Fresh for this run (they keep state, as the solver does). */
      std::vector<Postprocess::Listed>        postprocessors;
      std::unique_ptr<Solver::ExplicitSolver> solver;
      /**
       * The wall time of the segments before the checkpoint resumed from
       * (work redone after it, since the kill, is not counted).
       */
      double                                  wall_before_resume = 0;
      unsigned int                            first_step         = 0;
      double                                  first_time         = 0;
      std::ofstream                           csv;
      const std::string                       csv_name;
      /** The header the rows must match: the file's on resume, else the first row's names. */
      std::string                             csv_header;
      double                                  next_progress   = 0;
      double                                  last_checkpoint = 0;
      /** The progress line's recent pace and ETA. */
      RemainingTime                           remaining;
      std::optional<StopSignals>              signals;
    };


    RunSession::RunSession(const Run &run, std::ostream &out, const MPI_Comm communicator, const bool resume)
      : scenario(run)
      , out(out)
      , communicator(communicator)
      , resuming(resume)
      , root(Utilities::MPI::this_mpi_process(communicator) == 0)
      , state(run.vtu_series.size())
      , postprocessors(run.create_postprocessors())
      , csv_name(run.output.directory + "/time_history.csv")
    {
      // Set up first: a scenario that cannot start leaves no output behind.
      if (resume)
        resume_from_checkpoint();
      else
        start_new_run();
      first_step = solver->get_step();
      first_time = solver->get_time();
      print_setup();
      open_time_history();
    }


    void
    RunSession::resume_from_checkpoint()
    {
      const std::string &directory = scenario.output.directory;
      const std::string  folder    = Solver::find_checkpoint(directory);
      if (folder.empty())
        throw InputError("Output/Directory", "'" + directory + "' holds no checkpoint to resume from");
      solver             = scenario.create_solver(communicator);
      state              = RunState::parse(solver->resume(folder), scenario.vtu_series.size());
      wall_before_resume = state.wall_seconds;
      for (const auto &[name, postprocessor] : postprocessors)
        {
          const auto saved = state.postprocessors.find(Postprocess::column_suffix(name));
          if (saved == state.postprocessors.end() || state.postprocessors.size() != postprocessors.size())
            throw InputError("Output/Postprocessors",
                             "the list differs from the one the checkpoint in '" + folder +
                               "' was written with; a resumed run continues the same columns");
          postprocessor->load(saved->second);
        }
    }


    void
    RunSession::start_new_run()
    {
      solver = scenario.make_solver(communicator);
      for (const auto &listed : postprocessors)
        listed.postprocessor->check_scenario(*solver, scenario.time.end_time);
      // Rank 0 checks and creates the folder; everybody learns the verdict.
      std::string error;
      if (root)
        try
          {
            prepare_output_directory(scenario.output);
          }
        catch (const InputError &e)
          {
            error = e.what();
          }
      error = Utilities::MPI::broadcast(communicator, error, 0);
      if (!error.empty())
        throw InputError("Output/Directory", error.substr(error.find(": ") + 2));
    }


    void
    RunSession::print_setup() const
    {
      const unsigned int n_elements = solver->n_active_elements();
      // Selective mass scaling of solid shells: reported, as LS-DYNA does.
      const double added_mass = solver->added_mass();
      const double shell_mass = solver->shell_mass();
      if (!root)
        return;
      if (resuming)
        out << "Resuming from the checkpoint at t = " << solver->get_time() << " s, step " << first_step
            << '\n';
      out << "Collision: " << n_elements << " elements on " << Utilities::MPI::n_mpi_processes(communicator)
          << " rank(s), time step " << solver->get_time_step() << " s, end time "
          << scenario.time.end_time << " s\n";
      for (unsigned int k = 0; k < scenario.bodies.size(); ++k)
        {
          out << "  body '" << scenario.bodies[k].name() << "': " << scenario.bodies[k].summary() << '\n';
          const Solver::NonlocalAverage &nonlocal = solver->get_nonlocal_average();
          if (nonlocal.passes_of(k) > 0)
            {
              // About 3 mean sizes keep a burst of tensile erosion
              // independent of the time step (doc/ice_model.md).
              const double ratio = scenario.bodies[k].material_model().nonlocal_failure_length() /
                                   nonlocal.mean_size_of(k);
              std::ostringstream length;
              length << std::setprecision(2) << ratio;
              out << "    non-local failure: " << nonlocal.passes_of(k)
                  << " averaging passes over elements of mean size " << nonlocal.mean_size_of(k)
                  << " m, 'Nonlocal length' " << length.str() << " times that ("
                  << (ratio < 2.5 ? "below about 3 times, a burst of tensile erosion may move with the time step; " :
                                    "")
                  << "doc/ice_model.md, 'Non-local failure')\n";
            }
        }
      if (shell_mass > 0)
        out << "  solid shells: mass " << shell_mass << " kg, selective mass scaling adds " << added_mass
            << " kg (" << 100 * added_mass / shell_mass
            << " % of it) to the thickness modes; translational mass unchanged\n";
      out << "  parts (VTU field 'part'):";
      for (unsigned int p = 0; p < solver->get_parts().size(); ++p)
        out << (p > 0 ? "," : "") << ' ' << p << " = " << solver->get_parts()[p].name;
      out << '\n';
      if (const std::string rates = solver->subcycling_description(); !rates.empty())
        out << "  subcycling: " << rates << " (doc/formulation.md, 'Multi-rate time stepping')\n";
    }


    void
    RunSession::open_time_history()
    {
      if (root)
        {
          // Every parameter the run used, defaults included: the run can be
          // repeated from its output folder alone.
          write_file_atomically(scenario.output.directory + "/parameters.prm", scenario.used_parameters);
          if (resuming)
            {
              // The rows up to the checkpoint; later ones are written again.
              std::ifstream in(csv_name);
              std::string   line, kept;
              for (unsigned int n = 0; n <= state.csv_rows && std::getline(in, line); ++n)
                {
                  kept += line + '\n';
                  if (n == 0)
                    csv_header = line;
                }
              in.close();
              write_file_atomically(csv_name, kept);
              csv.open(csv_name, std::ios::app);
            }
          else
            csv.open(csv_name);
          csv << std::setprecision(9);
        }
      csv_header = Utilities::MPI::broadcast(communicator, csv_header, 0);
      if (root && resuming)
        for (unsigned int k = 0; k < scenario.vtu_series.size(); ++k)
          scenario.vtu_series[k].write_record(scenario.output.directory, state.series[k]);
    }


    void
    RunSession::record()
    {
      // The columns of every postprocessor, named where their values are
      // computed, so that the header and the rows cannot part.
      Postprocess::Columns columns;
      columns.add("time", solver->get_time());
      columns.add("dt", solver->get_time_step());
      for (const auto &listed : postprocessors)
        listed.postprocessor->evaluate(*solver, columns);
      if (csv_header.empty())
        {
          csv_header = columns.header();
          if (root)
            csv << csv_header << '\n';
        }
      else if (columns.header() != csv_header)
        throw InputError("Output/Postprocessors",
                         "the columns (" + columns.header() + ") differ from those of " + csv_name + " (" +
                           csv_header + "): the postprocessors, bodies, interfaces or probes changed "
                           "since the checkpoint");
      ++state.csv_rows;
      if (root)
        {
          const auto &row = columns.get();
          for (unsigned int k = 0; k < row.size(); ++k)
            csv << (k > 0 ? "," : "") << row[k].second;
          csv << std::endl; // flushed: a killed run keeps every finished row
        }
      solver->check_energy_balance(solver->energies());
    }


    void
    RunSession::write_every_series()
    {
      const auto &series = scenario.vtu_series;
      for (unsigned int k = 0; k < series.size(); ++k)
        series[k].write(*solver, scenario.output.directory, series[k].name, state.series[k]);
    }


    void
    RunSession::write_due_series()
    {
      const auto &series = scenario.vtu_series;
      for (unsigned int k = 0; k < series.size(); ++k)
        if (series[k].interval > 0 && solver->get_time() >= state.series[k].next && !solver->finished())
          {
            series[k].write(*solver, scenario.output.directory, series[k].name, state.series[k]);
            state.series[k].next += series[k].interval;
          }
    }


    void
    RunSession::checkpoint_now()
    {
      const auto start   = std::chrono::steady_clock::now();
      state.wall_seconds = wall_before_resume + wall();
      for (const auto &[name, postprocessor] : postprocessors)
        state.postprocessors[Postprocess::column_suffix(name)] = postprocessor->save();
      const auto   bytes   = Solver::write_checkpoint(*solver, scenario.output.directory, state.text());
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (root)
        out << "  checkpoint at t = " << solver->get_time() << " s (step " << solver->get_step()
            << "): " << std::setprecision(3) << bytes / 1e6 << " MB in " << seconds << " s" << std::endl
            << std::setprecision(6);
    }


    void
    RunSession::checkpoint_if_due()
    {
      // One collective word per step: a signal arrived on some rank, or
      // rank 0's clock says a checkpoint is due.
      const Solver::CheckpointSettings &checkpoint = scenario.checkpoint;
      int                               flags      = signals->received() ? 1 : 0;
      if (checkpoint.unit == Solver::CheckpointSettings::Unit::steps)
        flags |= solver->get_step() % static_cast<unsigned int>(checkpoint.interval) == 0 ? 2 : 0;
      else if (checkpoint.unit == Solver::CheckpointSettings::Unit::wall_seconds && root)
        flags |= wall() - last_checkpoint >= checkpoint.interval ? 2 : 0;
      flags = Utilities::MPI::max(flags, communicator);
      if (flags & 1)
        {
          checkpoint_now();
          const int signal = Utilities::MPI::max(signals->received(), communicator);
          throw RunInterrupted(signal, "stopped by signal " + std::to_string(signal) + " (" + strsignal(signal) +
                                         ") at t = " + std::to_string(solver->get_time()) +
                                         " s; a checkpoint was written, continue with 'ice-impact --resume " +
                                         scenario.output.directory + "'");
        }
      if ((flags & 2) && !solver->finished())
        {
          checkpoint_now();
          last_checkpoint = wall();
        }
    }


    void
    RunSession::print_progress()
    {
      if (!root || wall() < next_progress)
        return;
      const double end_time = scenario.time.end_time;
      const double fraction = solver->get_time() / end_time;
      remaining.add(wall(), solver->get_time(), solver->get_step());
      out << "  t = " << std::scientific << std::setprecision(3) << solver->get_time() << " s (" << std::fixed
          << std::setprecision(1) << 100 * fraction << " %), step " << solver->get_step() << ", "
          << std::setprecision(0) << remaining.steps_per_second() << " steps/s, ETA "
          << hms(remaining.seconds_left(end_time)) << std::endl;
      out.unsetf(std::ios::floatfield);
      out << std::setprecision(6);
      next_progress += scenario.history.progress_interval;
    }


    void
    RunSession::keep_last_good_state(const Solver::InstabilityError &error)
    {
      // Keep what is known: the state that went wrong, for inspection in
      // ParaView, and the last good state as VTU and checkpoint, from
      // which the run can be resumed with a smaller step. A step that
      // failed half-way (NaN, inversion) has already overwritten part of
      // the state; the last good one is rebuilt by replaying from the
      // last checkpoint (or the start), which restart reproduces exactly.
      const std::string &directory = scenario.output.directory;
      const VtuSeries &  main      = scenario.vtu_series[0];
      main.write(*solver, directory, "failed_state", state.series[0]);
      if (error.step > solver->get_step())
        {
          const std::string folder = Solver::find_checkpoint(directory);
          solver.reset();
          if (folder.empty())
            solver = scenario.make_solver(communicator);
          else
            {
              solver = scenario.create_solver(communicator);
              solver->resume(folder);
            }
          while (solver->get_step() + 1 < error.step)
            solver->advance();
        }
      main.write(*solver, directory, "solution", state.series[0]);
      checkpoint_now();
      const auto &snapshots = state.series[0].snapshots;
      if (root)
        out << "The last good state (step " << solver->get_step() << ", t = " << solver->get_time()
            << " s) is in " << directory << "/checkpoint and " << snapshots.back().second << "; the failed one in "
            << snapshots[snapshots.size() - 2].second << std::endl;
    }


    void
    RunSession::run()
    {
      signals.emplace();
      try
        {
          if (!resuming)
            {
              write_every_series();
              record();
              for (unsigned int k = 0; k < scenario.vtu_series.size(); ++k)
                state.series[k].next = scenario.vtu_series[k].interval;
            }
          // The pace is the stepping's: the setup and the first snapshot
          // (seconds for a large mesh, at t = 0) are not in it, and the
          // first progress line comes one interval into the stepping.
          remaining.add(wall(), solver->get_time(), solver->get_step());
          next_progress = wall() + scenario.history.progress_interval;
          while (!solver->finished())
            {
              solver->advance();
              if (solver->get_step() % scenario.history.history_interval == 0)
                record();
              write_due_series();
              checkpoint_if_due();
              print_progress();
            }
          record();
        }
      catch (const Solver::InstabilityError &error)
        {
          keep_last_good_state(error);
          throw;
        }
      write_every_series();
      if (root && solver->whole_body_eroded())
        out << "Every deformable element has eroded at t = " << solver->get_time()
            << " s: the run ends before its end time.\n";
      write_summary();
    }


    void
    RunSession::write_summary() const
    {
      const double cycles = Utilities::MPI::sum(solver->element_cycles(), communicator);
      if (!root)
        return;
      const std::string &directory = scenario.output.directory;
      std::ofstream      curves(directory + "/design_curves.csv");
      curves << "name,coefficient_MPa,exponent\n";
      for (const auto &c : scenario.history.design_curves)
        curves << c.name << ',' << c.coefficient << ',' << c.exponent << '\n';
      curves.close();

      const double seconds = wall();
      out << "Summary\n"
          << "  wall time            " << hms(seconds) << " (" << std::setprecision(4) << seconds << " s"
          << (resuming ? " since the resume" : "") << ")\n";
      if (resuming)
        out << "  wall time of the run " << hms(wall_before_resume + seconds) << " ("
            << wall_before_resume + seconds << " s, this segment and those up to the checkpoints it resumed from)\n";
      out << "  steps                " << solver->get_step() << '\n'
          << "  element-cycles/s     " << std::setprecision(4) << cycles / seconds << " ("
          << 1e9 * seconds / cycles << " ns per element-cycle, all ranks)\n";
      for (const auto &listed : postprocessors)
        listed.postprocessor->write_summary(out);
      out << "Results in " << directory << "/ (time_history.csv, solution.pvd)\n";
      if (scenario.output.plots && run_plot_script("plot_collision.py", shell_quote(directory)))
        out << "Plots: " << directory << "/pressure_area.png, force_penetration.png, energies.png\n";
    }


    void
    Run::execute(std::ostream &out, const MPI_Comm communicator, const bool resume) const
    {
      RunSession session(*this, out, communicator, resume);
      session.run();
    }
  } // namespace Collision
} // namespace IceImpact
