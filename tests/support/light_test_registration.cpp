// The out-of-line half of light_test_registration.hpp: GoogleTest's test registration, compiled
// once for the whole suite.
#include "light_test_registration.hpp"

namespace hamilton::test::registration {
namespace {

class Factory final : public ::testing::internal::TestFactoryBase {
 public:
  explicit Factory(MakeTest make) : make_(make) {}
  ::testing::Test* CreateTest() override { return make_(); }

 private:
  MakeTest make_;
};

}  // namespace

bool register_test(const char* suite, const std::string* type_suffix, const char* type_param, const char* name,
                   const char* file, int line, ::testing::internal::TypeId fixture_id,
                   ::testing::internal::SetUpTestSuiteFunc set_up, ::testing::internal::TearDownTestSuiteFunc tear_down,
                   MakeTest make) {
  const std::string full_suite = type_suffix == nullptr ? std::string(suite) : std::string(suite) + "/" + *type_suffix;
  // As GoogleTest's SuiteApiResolver: the default (empty) suite hooks are not registered.
  if (set_up == &::testing::Test::SetUpTestSuite) set_up = nullptr;
  if (tear_down == &::testing::Test::TearDownTestSuite) tear_down = nullptr;
  ::testing::internal::MakeAndRegisterTestInfo(full_suite.c_str(), name, type_param, nullptr,
                                               ::testing::internal::CodeLocation(file, line), fixture_id, set_up,
                                               tear_down, new Factory(make));
  return true;
}

}  // namespace hamilton::test::registration
