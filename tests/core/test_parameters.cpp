// Parameter schemas: declaration, parsing of XML text per type, conversion of API values.
#include <stride/core/object.hpp>
#include <stride/core/parameters.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace stride::core;

TEST(Parameters, DeclarationRecordsTypeDefaultUnitAndDoc) {
  ParameterSchema s;
  s.real("kp").value(10.0).unit("1/s^2").doc("stiffness");
  s.vec3("target").unit("m").doc("target");
  ASSERT_EQ(s.size(), 2);
  const auto& kp = s.specs()[0];
  EXPECT_EQ(kp.name, "kp");
  EXPECT_EQ(kp.type, ParamType::Real);
  EXPECT_FALSE(kp.required());
  EXPECT_EQ(std::get<double>(*kp.default_value), 10.0);
  EXPECT_EQ(kp.unit, "1/s^2");
  EXPECT_EQ(kp.doc, "stiffness");
  EXPECT_TRUE(s.specs()[1].required());
  EXPECT_EQ(s.find("target"), 1);
  EXPECT_EQ(s.find("nope"), -1);
  EXPECT_EQ(s.names(), "kp, target");
}

TEST(Parameters, DuplicateOrMistypedDeclarationIsAPluginBug) {
  ParameterSchema s;
  s.real("kp");
  EXPECT_THROW(s.real("kp"), std::logic_error);
  // A default of the wrong C++ type does not compile with the typed declarations; the untyped one checks.
  EXPECT_THROW(ParamDecl(s, s.integer("n").key().index).defaultValue(std::string("three")), std::logic_error);
  EXPECT_THROW(s.vec3("p").value(Eigen::VectorXd(Eigen::VectorXd::Zero(2))), std::logic_error);
  EXPECT_NO_THROW(s.real("r").value(2));  // an int default of a real parameter is converted
  EXPECT_EQ(std::get<double>(*s.specs()[3].default_value), 2.0);
}

TEST(Parameters, ParsesEveryType) {
  ParameterSchema s;
  s.real("r").infinite();
  s.integer("i");
  s.boolean("b");
  s.string("s");
  s.vector("v");
  s.vec3("p");
  s.frame("f");
  s.vector("v2").fixedSize(2);
  const auto& sp = s.specs();
  EXPECT_EQ(std::get<double>(parseParamValue(sp[0], " -1.5e-3 ")), -1.5e-3);
  EXPECT_TRUE(std::isinf(std::get<double>(parseParamValue(sp[0], "-inf"))));
  EXPECT_EQ(std::get<int>(parseParamValue(sp[1], "42")), 42);
  EXPECT_EQ(std::get<bool>(parseParamValue(sp[2], "true")), true);
  EXPECT_EQ(std::get<bool>(parseParamValue(sp[2], "0")), false);
  EXPECT_EQ(std::get<std::string>(parseParamValue(sp[3], " a b ")), "a b");
  const auto v = std::get<Eigen::VectorXd>(parseParamValue(sp[4], "1, 2 3,4"));
  ASSERT_EQ(v.size(), 4);
  EXPECT_EQ(v[3], 4.0);
  const auto p = std::get<Eigen::Vector3d>(parseParamValue(sp[5], "0.1 0.2 0.3"));
  EXPECT_EQ(p.z(), 0.3);
  EXPECT_EQ(std::get<std::string>(parseParamValue(sp[6], "r_hand")), "r_hand");
  EXPECT_EQ(std::get<Eigen::VectorXd>(parseParamValue(sp[7], "1 2")).size(), 2);
}

TEST(Parameters, RejectsBadTextWithWhatWasExpected) {
  ParameterSchema s;
  s.real("r");
  s.integer("i");
  s.boolean("b");
  s.vec3("p");
  s.vector("v2").fixedSize(2);
  s.frame("f");
  const auto& sp = s.specs();
  auto message = [](const ParameterSpec& spec, const char* text) {
    try {
      parseParamValue(spec, text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(sp[0], "ten").find("expected a real number, got 'ten'"), std::string::npos);
  EXPECT_NE(message(sp[0], "1.5m").find("expected a real number"), std::string::npos);
  EXPECT_NE(message(sp[1], "2.5").find("expected an integer"), std::string::npos);
  EXPECT_NE(message(sp[2], "yes").find("expected true or false"), std::string::npos);
  EXPECT_NE(message(sp[3], "1 2").find("expected 3 numbers"), std::string::npos);
  EXPECT_NE(message(sp[3], "1 x 2").find("element 2 is 'x'"), std::string::npos);
  EXPECT_NE(message(sp[4], "1 2 3").find("expected a vector of 2 elements, got 3"), std::string::npos);
  EXPECT_NE(message(sp[5], "").find("expected a frame name"), std::string::npos);
}

TEST(Parameters, ValuesChangeInPlaceSoHandlesSeeThem) {
  ParameterSchema s;
  s.vec3("p").value(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  s.real("k").value(1.0);
  std::vector<ParamValue> init{*s.specs()[0].default_value, *s.specs()[1].default_value};
  ParameterValues values(&s, std::move(init));
  Param<Eigen::Vector3d> p(&values.at(0));
  Param<double> k(&values.at(1));
  values.set(0, Eigen::Vector3d(1, 2, 3));
  values.set(1, 7);  // int → real
  EXPECT_EQ(p->y(), 2.0);
  EXPECT_EQ(*k, 7.0);
  EXPECT_THROW(values.set(1, std::string("x")), std::invalid_argument);
  EXPECT_THROW(values.set(0, Eigen::VectorXd(Eigen::VectorXd::Zero(4))), std::invalid_argument);
  EXPECT_EQ(formatParamValue(values.at(0)), "1 2 3");
}

TEST(Parameters, FormatsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(formatParamValue(0.3), "0.3");
  EXPECT_EQ(formatParamValue(Eigen::Vector3d(0.1, -0.25, 1e-12)), "0.1 -0.25 1e-12");
  EXPECT_EQ(formatParamValue(7), "7");
  EXPECT_EQ(formatParamValue(true), "true");
  ParameterSchema s;
  s.real("r");
  for (double x : {0.1 + 0.2, 1.0 / 3.0, -6.02214076e23, 5e-324}) {
    EXPECT_EQ(std::get<double>(parseParamValue(s.specs()[0], formatParamValue(x))), x) << formatParamValue(x);
  }
  EXPECT_THROW(parseParamValue(s.specs()[0], "1e400"), std::invalid_argument);  // overflow is not a value
}

TEST(Parameters, TypedDeclarationsReturnKeysInDeclarationOrder) {
  ParameterSchema s;
  const ParamKey<double> kp = s.real("kp").value(1.0);
  const ParamKey<Eigen::Vector3d> target = s.vec3("target");
  const ParamKey<std::string> mode = s.choice("mode", {"fixed", "on_demand"}).value("fixed");
  EXPECT_EQ(kp.index, 0);
  EXPECT_EQ(target.index, 1);
  EXPECT_EQ(mode.index, 2);
  EXPECT_EQ(s.specs()[2].type, ParamType::Choice);
}

TEST(Parameters, RangeFinitenessAndChoicesAreCheckedOnEveryValue) {
  ParameterSchema s;
  s.real("kp").value(10.0).min(0.0);
  s.real("max_velocity").value(std::numeric_limits<double>::infinity()).min(0.0).infinite();
  s.integer("n").value(2).range(1, 4);
  s.vector("weights").value(Eigen::VectorXd::Ones(2)).range(0.0, 1.0);
  s.choice("gait", {"fixed", "on_demand"}).value("fixed");
  const auto& sp = s.specs();
  auto domainError = [](const ParameterSpec& spec, const char* text) {
    try {
      parseParamValue(spec, text);
    } catch (const std::domain_error& e) {
      return std::string(e.what());
    }
    return std::string("no domain error");
  };
  EXPECT_EQ(domainError(sp[0], "-1"), "the value must be >= 0, got -1");
  EXPECT_EQ(domainError(sp[0], "nan"), "the value is NaN");
  EXPECT_EQ(domainError(sp[0], "inf"), "the value must be finite, got inf");
  EXPECT_TRUE(std::isinf(std::get<double>(parseParamValue(sp[1], "inf"))));
  EXPECT_EQ(domainError(sp[1], "-inf"), "the value must be >= 0, got -inf");
  EXPECT_EQ(domainError(sp[2], "5"), "the value must be in [1, 4], got 5");
  EXPECT_EQ(domainError(sp[3], "0.5 1.5"), "element 2 must be in [0, 1], got 1.5");
  EXPECT_EQ(domainError(sp[4], "walk"), "expected one of fixed, on_demand, got 'walk'");
  EXPECT_EQ(std::get<std::string>(parseParamValue(sp[4], "on_demand")), "on_demand");
  // The same checks on values given through the API (Controller::setParameter).
  EXPECT_THROW(convertParamValue(sp[0], -0.5), std::domain_error);
  EXPECT_THROW(convertParamValue(sp[2], 0), std::domain_error);
  EXPECT_EQ(std::get<double>(convertParamValue(sp[0], 3)), 3.0);
}

TEST(Parameters, ADefaultOutsideItsDeclarationIsAPluginBug) {
  auto checked = [](auto declare) {
    ParameterSchema s;
    declare(s);
    s.checkDefaults();
  };
  // In either order of the fluent calls.
  EXPECT_THROW(checked([](ParameterSchema& s) { s.real("kp").value(-1.0).min(0.0); }), std::logic_error);
  EXPECT_THROW(checked([](ParameterSchema& s) { s.real("kd").min(0.0).value(-1.0); }), std::logic_error);
  EXPECT_THROW(checked([](ParameterSchema& s) { s.real("m").value(std::numeric_limits<double>::infinity()); }),
               std::logic_error);  // no infinite()
  EXPECT_NO_THROW(checked([](ParameterSchema& s) {
    s.real("m").value(std::numeric_limits<double>::infinity()).infinite();
  }));
  EXPECT_THROW(checked([](ParameterSchema& s) { s.choice("c", {"a", "b"}).value("z"); }), std::logic_error);
  ParameterSchema s;
  EXPECT_THROW(s.choice("none", {}), std::logic_error);
  EXPECT_THROW(s.string("name").range(0.0, 1.0), std::logic_error);
  EXPECT_THROW(s.integer("i").infinite(), std::logic_error);
  EXPECT_THROW(s.real("empty").range(1.0, 0.0), std::logic_error);
  EXPECT_THROW(ParamDecl(s, s.component<Component>("robot").value("robot").operator ComponentKey<Component>().index).live(),
               std::logic_error);  // a component reference is fixed at load time
}

TEST(Parameters, DescribeSaysTypeRangeUnitLivenessAndDoc) {
  ParameterSchema s;
  s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("stiffness");
  s.integer("n").value(2).range(1, 4);
  s.choice("gait", {"fixed", "on_demand"}).value("fixed").doc("when steps are taken");
  s.vector("v").fixedSize(3);
  EXPECT_EQ(s.specs()[0].describe(), "'kp' (real >= 0, 1/s^2, live): stiffness");
  EXPECT_EQ(s.specs()[1].describe(), "'n' (int in [1, 4])");
  EXPECT_EQ(s.specs()[2].describe(), "'gait' (choice: fixed|on_demand): when steps are taken");
  EXPECT_EQ(s.specs()[3].describe(), "'v' (vector of 3)");
}
