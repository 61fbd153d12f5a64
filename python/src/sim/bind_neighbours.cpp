// Binding of neighbours.hpp: the order of a world's moving discs in the Simulation's neighbour
// search, for the nodes that give their controller the discs they perceive.
#include <cstddef>
#include <string>

#include "bind_common.hpp"
#include "vofleet/sim/neighbours.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_neighbours(py::module_& m) {
  m.def(
      "neighbour_position",
      [](std::size_t id, std::size_t robot_count, std::size_t human_count) {
        if (id >= robot_count + human_count) {
          throw py::index_error("id: " + std::to_string(id) + " is no disc of " + std::to_string(robot_count) +
                                " robots and " + std::to_string(human_count) + " humans");
        }
        return neighbour_position(id, robot_count, human_count);
      },
      py::arg("id"), py::arg("robot_count"), py::arg("human_count"),
      "Where the moving disc `id` (robot j is j, human h is robot_count + h) stands in the "
      "Simulation's neighbour index, whose order breaks ties at equal distance: the humans first, "
      "the last one first, then the robots by index. Raises IndexError for an id out of range.");
}

}  // namespace vofleet_py
