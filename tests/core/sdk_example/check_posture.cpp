// Loads the example hierarchy and checks that the posture rows reached the solver: with one equality
// level of full rank, the command must be the PD law itself.
#include <stride/core/controller.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_posture posture.xml\n";
    return 2;
  }
  try {
    stride::core::Controller controller(argv[1]);
    stride::core::RobotState s = controller.initialState();
    const Eigen::VectorXd q_ref = s.q.tail(s.q.size() - 7);
    for (Eigen::Index i = 7; i < s.q.size(); ++i) s.q[i] += 0.01 * static_cast<double>(i % 5);
    for (Eigen::Index i = 0; i < s.v.size(); ++i) s.v[i] = 0.02 * static_cast<double>(i % 3) - 0.01;
    const auto& r = controller.update(s, 0.0);
    if (r.status != stride::core::CycleStatus::Solved) {
      std::cerr << "cycle status " << stride::core::toString(r.status) << ": " << r.message << "\n";
      return 1;
    }
    const int nj = static_cast<int>(q_ref.size());
    Eigen::VectorXd expected(6 + nj);
    expected.head<6>() = -1.0 * s.v.head<6>();
    expected.tail(nj) = 25.0 * (q_ref - s.q.tail(nj)) - 10.0 * s.v.tail(nj);
    const double err = (controller.value("qdd") - expected).norm();
    std::cout << "qdd error " << err << " over " << 6 + nj << " rows, solve " << r.timing.solve * 1e3 << " ms\n";
    return err < 1e-9 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
