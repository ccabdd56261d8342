#pragma once
// GoogleTest's TEST and TYPED_TEST with the registration compiled once.
//
// Measured (g++ 12, -O2): 225 empty TYPED_TEST instances cost 11 CPU-s to compile and 590 kB of
// code, 225 empty TESTs 5.7 s. Nearly all of it is the registration that each macro expands
// inline: TypeParameterizedTest's recursion, a TestFactoryImpl per test, SuiteApiResolver's
// checks and the test's name strings, optimised again in every translation unit. The macros here
// keep GoogleTest's semantics (the same test classes, fixtures, TypeParam / TestFixture,
// SetUpTestSuite / TearDownTestSuite, test and suite names, "TypeParam = ..." in the listings)
// and pass each test to one out-of-line function, register_test (light_test_registration.cpp).
// What remains per test is its class, its body and a function pointer.
//
// Included by test_support.hpp right after <gtest/gtest.h>; TEST_F, TEST_P and TYPED_TEST_P
// stay GoogleTest's own.

#include <gtest/gtest.h>

#include <string>

namespace hamilton::test::registration {

using MakeTest = ::testing::Test* (*)();

/// Registers one test with GoogleTest (the work of MakeAndRegisterTestInfo and of the factory),
/// out of line. The suite's full name is suite, or suite + "/" + type_suffix for a typed test
/// (type_param non-null, "TypeParam = ..." in the listings).
bool register_test(const char* suite, const std::string* type_suffix, const char* type_param, const char* name,
                   const char* file, int line, ::testing::internal::TypeId fixture_id,
                   ::testing::internal::SetUpTestSuiteFunc set_up, ::testing::internal::TearDownTestSuiteFunc tear_down,
                   MakeTest make);

/// What a typed test registers for one type, computed once per (name generator, type) and
/// translation unit instead of once per test: GoogleTest's "TypeParam" name and the suite suffix.
template <class NameGenerator, class T>
struct TypeNames {
  static const TypeNames& get(int index) {
    static const TypeNames names{::testing::internal::GetTypeName<T>(), NameGenerator::template GetName<T>(index)};
    return names;
  }
  std::string type_param;
  std::string suffix;
};

/// A fixture's SetUpTestSuite / TearDownTestSuite (protected, hence taken from a derived class,
/// as GoogleTest's SuiteApiResolver does).
template <class Fixture>
struct SuiteHooks : Fixture {
  static constexpr ::testing::internal::SetUpTestSuiteFunc set_up = &Fixture::SetUpTestSuite;
  static constexpr ::testing::internal::TearDownTestSuiteFunc tear_down = &Fixture::TearDownTestSuite;
};

template <template <class> class Fixture, template <class> class TestClass, class NameGenerator, class Types>
struct TypedRegistration;

/// TYPED_TEST's registration: one register_test call per type of the suite's list, named by the
/// suite's name generator as GoogleTest does ("Suite/" + GetName<T>(index)).
template <template <class> class Fixture, template <class> class TestClass, class NameGenerator, class... Ts>
struct TypedRegistration<Fixture, TestClass, NameGenerator, ::testing::internal::Types<Ts...>> {
  static bool run(const char* suite, const char* name, const char* file, int line) {
    int index = 0;
    (register_one<Ts>(suite, name, file, line, index++), ...);
    return true;
  }
  template <class T>
  static ::testing::Test* make() {
    return new TestClass<T>;
  }
  template <class T>
  static void register_one(const char* suite, const char* name, const char* file, int line, int index) {
    const TypeNames<NameGenerator, T>& names = TypeNames<NameGenerator, T>::get(index);
    register_test(suite, &names.suffix, names.type_param.c_str(), name, file, line,
                  ::testing::internal::GetTypeId<Fixture<T>>(), SuiteHooks<Fixture<T>>::set_up,
                  SuiteHooks<Fixture<T>>::tear_down, &make<T>);
  }
};

}  // namespace hamilton::test::registration

#undef TEST
#define TEST(SuiteName, TestName)                                                                           \
  class GTEST_TEST_CLASS_NAME_(SuiteName, TestName) : public ::testing::Test {                            \
    void TestBody() override;                                                                             \
                                                                                                          \
   public:                                                                                                \
    static ::testing::Test* make() { return new GTEST_TEST_CLASS_NAME_(SuiteName, TestName); }            \
  };                                                                                                      \
  [[maybe_unused]] static const bool gtest_##SuiteName##_##TestName##_registered_ =                       \
      ::hamilton::test::registration::register_test(                                                      \
          #SuiteName, nullptr, nullptr, #TestName, __FILE__, __LINE__, ::testing::internal::GetTestTypeId(), \
          &::testing::Test::SetUpTestSuite, &::testing::Test::TearDownTestSuite,                          \
          &GTEST_TEST_CLASS_NAME_(SuiteName, TestName)::make);                                            \
  void GTEST_TEST_CLASS_NAME_(SuiteName, TestName)::TestBody()

#undef TYPED_TEST
#define TYPED_TEST(SuiteName, TestName)                                                                     \
  template <typename gtest_TypeParam_>                                                                    \
  class GTEST_TEST_CLASS_NAME_(SuiteName, TestName) : public SuiteName<gtest_TypeParam_> {                \
    typedef SuiteName<gtest_TypeParam_> TestFixture;                                                      \
    typedef gtest_TypeParam_ TypeParam;                                                                   \
    void TestBody() override;                                                                             \
  };                                                                                                      \
  [[maybe_unused]] static const bool gtest_##SuiteName##_##TestName##_registered_ =                       \
      ::hamilton::test::registration::TypedRegistration<                                                  \
          SuiteName, GTEST_TEST_CLASS_NAME_(SuiteName, TestName), GTEST_NAME_GENERATOR_(SuiteName),       \
          GTEST_TYPE_PARAMS_(SuiteName)>::run(#SuiteName, #TestName, __FILE__, __LINE__);                 \
  template <typename gtest_TypeParam_>                                                                    \
  void GTEST_TEST_CLASS_NAME_(SuiteName, TestName)<gtest_TypeParam_>::TestBody()
