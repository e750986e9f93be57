// The inverse-study log read by the names of its outputs, not by their positions: a log whose
// columns come in another order reads back the same evaluations, and a log naming an output
// this version does not have is refused, naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <hdf5.h>

#include "core/errors.h"
#include "core/h5_util.h"
#include "inverse/inverse_log.h"
#include "inverse/laboratories.h"
#include "tests/temp_dir.h"

using namespace granlab::inverse;

namespace {

InverseLog two_evaluations() {
  InverseLog log;
  log.fingerprint = "f", log.study = "s", log.keys = {"bond.E_Pa"};
  for (int i = 0; i < 2; ++i) {
    Evaluation e;
    e.x = {1e10 * (i + 1)};
    for (std::size_t j = 0; j < kNumOutputs; ++j) e.y[j] = 100.0 * i + double(j), e.se[j] = 0.5 + double(j);
    e.objective = i;
    log.evaluations.push_back(e);
  }
  return log;
}

// Rewrites /outputs (and /standard_error) with their columns in `order` and the names to match.
void reorder_columns(const std::string& path, const std::vector<std::size_t>& order, const std::string& rename = "") {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* set : {"outputs", "standard_error"}) {
    hsize_t rows = 0;
    const std::vector<double> v = granlab::h5::read<double>(f, set, &rows);
    const std::size_t m = v.size() / rows;
    std::vector<double> w(v.size());
    std::string names;
    for (std::size_t c = 0; c < m; ++c) {
      for (std::size_t r = 0; r < rows; ++r) w[r * m + c] = v[r * m + order[c]];
      const std::string name = order[c] == 0 && !rename.empty() ? rename : output_names()[order[c]];
      names += (c ? "\n" : "") + name;
    }
    H5Ldelete(f, set, H5P_DEFAULT);
    granlab::h5::write(f, set, w.data(), rows, m, {"1", "reordered"});
    const hid_t d = H5Dopen2(f, set, H5P_DEFAULT);
    granlab::h5::write_attr(d, "names", names);
    H5Dclose(d);
  }
  H5Fclose(f);
}

}  // namespace

TEST(InverseLog, ColumnsAreReadByTheirNames) {
  const std::string path = granlab::testing::test_dir().file("log.h5");
  const InverseLog log = two_evaluations();
  write_inverse_log(path, log);
  std::vector<std::size_t> order(kNumOutputs);
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = order.size() - 1 - j;
  reorder_columns(path, order);
  const InverseLog back = read_inverse_log(path);
  ASSERT_EQ(back.evaluations.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < kNumOutputs; ++j) {
      EXPECT_EQ(back.evaluations[i].y[j], log.evaluations[i].y[j]) << output_names()[j];
      EXPECT_EQ(back.evaluations[i].se[j], log.evaluations[i].se[j]) << output_names()[j];
    }
}

TEST(InverseLog, AnOutputThisVersionDoesNotHaveIsNamed) {
  const std::string path = granlab::testing::test_dir().file("log.h5");
  write_inverse_log(path, two_evaluations());
  std::vector<std::size_t> order(kNumOutputs);
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  reorder_columns(path, order, "c_x_retired_m_s");
  try {
    read_inverse_log(path);
    ADD_FAILURE() << "no InputError";
  } catch (const granlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'c_x_retired_m_s'"), std::string::npos) << e.what();
  }
}
