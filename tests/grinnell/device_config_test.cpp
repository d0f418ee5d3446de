// The two configurations and their switches (docs/gmr27.md, "Configurations"; gmr27-sources.md,
// "Pixel stores", "Video control" and "Peripheral map").
#include <gtest/gtest.h>

#include <set>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::device::ChannelRole;
using grinnell::device::Peripheral;

TEST(Config, DefaultIsTheUtahUnit) {
  const Config c = Config::standard();
  EXPECT_EQ(c.name, "default");
  ASSERT_EQ(c.channels.size(), 4u);
  EXPECT_EQ(c.channels[0].role, ChannelRole::Red);
  EXPECT_EQ(c.channels[1].role, ChannelRole::Green);
  EXPECT_EQ(c.channels[2].role, ChannelRole::Blue);
  EXPECT_EQ(c.channels[3].role, ChannelRole::Overlay);
  EXPECT_EQ(c.channels[0].bits, 8);
  EXPECT_EQ(c.displayedLines, 512);
  EXPECT_EQ(c.peripheralBit(Peripheral::ZoomPan), 7);     // SPD 0200
  EXPECT_EQ(c.peripheralBit(Peripheral::ColourMaps), 5);  // SPD 040
  EXPECT_EQ(c.peripheralBit(Peripheral::MemoryReadback), 8);
  EXPECT_EQ(c.peripheralBit(Peripheral::ByteUnpacker), 9);
  EXPECT_EQ(c.imageDataMask(), 0377u);
}

TEST(Config, MarylandIsTheUmdUnit) {
  const Config c = Config::maryland();
  ASSERT_EQ(c.channels.size(), 3u);
  EXPECT_EQ(c.channels[0].role, ChannelRole::ImageLow);
  EXPECT_EQ(c.channels[1].role, ChannelRole::ImageHigh);
  EXPECT_EQ(c.channels[2].role, ChannelRole::Overlay);  // LDC 04
  EXPECT_EQ(c.displayedLines, 480);
  EXPECT_EQ(c.peripheralBit(Peripheral::ZoomPan), -1);
  EXPECT_EQ(c.peripheralBit(Peripheral::Digitizer), 1);  // UMD DIGITZ 120002
  EXPECT_EQ(c.imageDataMask(), 07777u);
  Device d(c);
  EXPECT_EQ(d.colourMaps().size(), 4096);
  EXPECT_EQ(d.colourMaps().mapCount(), 1);
  EXPECT_EQ(d.colourMaps().entry(0, 4095), 4095u);
}

TEST(Config, MarylandShowsSixteenLevelsPerChannel) {
  // The box writer's Maryland data (docs/box-writer.md): (B>>4)<<8 | (G>>4)<<4 | (R>>4); each
  // 8-bit code keeps 4 bits.
  Device d(Config::maryland());
  std::set<int> reds;
  run(d, {enc::LDC(3), enc::LUM(lum::EBA), enc::LEB(1), enc::LEA(0), enc::LLA(0)});
  for (unsigned code = 0; code < 256; ++code) run(d, {enc::WID(code >> 4)});
  const auto f = d.video();
  for (int x = 0; x < 256; ++x) reds.insert(f.pixel(x, 479)[0]);
  EXPECT_EQ(reds.size(), 16u);
  EXPECT_EQ(*reds.rbegin(), 255);
  EXPECT_EQ(f.pixel(17, 479)[0], 17);  // code 17 -> level 1 -> 17
}

TEST(Config, ParseSpecsAndSwitches) {
  std::string error;
  auto c = Config::parse("maryland:lsm-masks-wid=on,wgd-order=lsb-first", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->name, "maryland");
  EXPECT_TRUE(c->lsmMasksWid);
  EXPECT_FALSE(c->wgdMsbFirst);
  EXPECT_EQ(c->spec(), "maryland:lsm-masks-wid=on,wgd-order=lsb-first");
  EXPECT_EQ(Config::standard().spec(), "default");
  EXPECT_FALSE(Config::parse("utah", error));
  EXPECT_NE(error.find("unknown configuration 'utah'"), std::string::npos);
  EXPECT_FALSE(Config::parse("default:nonsense=1", error));
  EXPECT_NE(error.find("unknown configuration switch 'nonsense'"), std::string::npos);
  EXPECT_FALSE(Config::parse("default:additive=maybe", error));
  EXPECT_NE(error.find("additive takes transparent|ignored"), std::string::npos);
  EXPECT_FALSE(Config::parse("default:pan-origin", error));
}

TEST(Config, EverySwitchRoundTripsThroughItsName) {
  for (const Config::OptionInfo& o : Config::options()) {
    Config c = Config::standard();
    const std::string values(o.values);
    const std::string second = values.substr(values.find('|') + 1);
    std::string error;
    ASSERT_TRUE(c.set(o.name, second, error)) << o.name << ": " << error;
    EXPECT_EQ(c.get(o.name), second) << o.name;
    auto back = Config::parse(c.spec(), error);
    ASSERT_TRUE(back) << c.spec() << ": " << error;
    EXPECT_EQ(back->get(o.name), second);
  }
}

}  // namespace
