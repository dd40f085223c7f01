// Runs the example hierarchy for one second in closed loop and counts the heap allocations inside every
// Controller::update: after the first cycle (which sizes the workspaces) there must be none.
#include <stride/testing/update_allocations.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_allocations posture.xml\n";
    return 2;
  }
  try {
    stride::core::Controller controller(argv[1]);
    stride::core::RobotState s = controller.initialState();
    s.v.setConstant(0.05);
    const auto n = stride::testing::countUpdateAllocations(controller, s, 1.0, 0.005);
    if (!n.failure.empty()) {
      std::cerr << n.failure << "\n";
      return 1;
    }
    std::cout << n.cycles << " cycles: " << n.first_cycle << " allocations in the first, " << n.later
              << " in the others\n";
    return n.later == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
