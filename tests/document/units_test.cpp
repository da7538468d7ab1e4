// Document units: metres per unit and their names as documents write them.
#include "document/units.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

TEST(MetresPerUnit, ConvertsEachUnitToMetres) {
  EXPECT_DOUBLE_EQ(metres_per_unit(Units::Millimetres), 0.001);
  EXPECT_DOUBLE_EQ(metres_per_unit(Units::Centimetres), 0.01);
  EXPECT_DOUBLE_EQ(metres_per_unit(Units::Metres), 1.0);
  EXPECT_DOUBLE_EQ(96 * metres_per_unit(Units::Pixels), 0.0254);  // 96 pixels to the inch
}

TEST(UnitsName, IsWhatADocumentWrites) {
  EXPECT_STREQ(units_name(Units::Millimetres), "mm");
  EXPECT_STREQ(units_name(Units::Centimetres), "cm");
  EXPECT_STREQ(units_name(Units::Metres), "m");
  EXPECT_STREQ(units_name(Units::Pixels), "px");
}

}  // namespace
}  // namespace orchid
