#include "enskog/app/run_observers.hpp"

#include <algorithm>
#include <cmath>

#include "enskog/app/run_simulation.hpp"
#include "enskog/app/thread_count.hpp"
#include "enskog/measure/bond_order_observer.hpp"
#include "enskog/measure/cohesive_rdf_observer.hpp"
#include "enskog/measure/pressure_tensor_observer.hpp"
#include "enskog/measure/rdf_observer.hpp"
#include "enskog/measure/shear_observer.hpp"
#include "enskog/measure/snapshot_observer.hpp"
#include "enskog/measure/structure_observer.hpp"
#include "enskog/measure/velocity_histogram_observer.hpp"

namespace enskog {

RunObservers make_run_observers(const RunConfig& config, const System& system, const std::filesystem::path& out_dir,
                                bool resuming) {
  RunObservers observers;
  auto thermo = std::make_unique<ThermoObserver>(out_dir / "timeseries.csv", config.hard(), resuming);
  observers.thermo = thermo.get();
  observers.all.push_back(std::move(thermo));
  const MeasureSettings& m = config.measure;
  observers.all.push_back(std::make_unique<PressureTensorObserver>(
      config.contact.restitution, GreenKuboSettings{m.viscosity_green_kubo, m.green_kubo_time}));
  if (config.shear.rate != 0.0)
    observers.all.push_back(std::make_unique<ShearObserver>(config.contact.restitution, config.drive.kind == "none"));
  observers.all.push_back(
      std::make_unique<VelocityHistogramObserver>(m.histogram_times, static_cast<int>(m.histogram_bins), system.mass));
  if (m.rdf_every > 0) {
    const double rdf_max = m.rdf_max > 0.0 ? m.rdf_max : std::min(3.0 * system.diameter, 0.5 * system.box.length());
    const int threads = config.hard() ? 1 : soft_threads_to_use(config.run.threads, system.size());
    observers.all.push_back(
        std::make_unique<RdfObserver>(rdf_max, static_cast<int>(m.rdf_bins), static_cast<int>(m.rdf_every), threads));
  }
  if (m.snapshot_interval > 0.0 || m.snapshot_final) {
    SnapshotSettings snapshots;
    snapshots.interval = m.snapshot_interval;
    snapshots.xyz = m.snapshot_format != "vtp";
    snapshots.vtp = m.snapshot_format != "xyz";
    snapshots.final = m.snapshot_final;
    observers.all.push_back(std::make_unique<SnapshotObserver>(out_dir, snapshots, system, resuming));
  }
  if (m.bond_order_interval > 0.0) observers.all.push_back(std::make_unique<BondOrderObserver>(m.bond_order_interval));
  // y3 from the pair distribution beside the virial's, wherever there is cohesion.
  // Not sheared: the cell search finds pairs through unsheared images only.
  if (!config.hard() && config.contact.hamaker > 0.0 && m.cohesive_rdf_every > 0 && config.shear.rate == 0.0)
    observers.all.push_back(
        std::make_unique<CohesiveRdfObserver>(make_contact_law(config.contact, system.mass, system.diameter).cohesion,
                                              config.run.max_overlap, static_cast<int>(m.cohesive_rdf_every)));
  if (m.structure_interval > 0.0) {
    // About 16 particles per cell for the local temperature.
    const int cells = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(system.size()) / 16.0)));
    observers.all.push_back(std::make_unique<StructureObserver>(
        m.structure_interval, system.diameter + config.contact.cohesion_range, cells));
  }
  return observers;
}

}  // namespace enskog
