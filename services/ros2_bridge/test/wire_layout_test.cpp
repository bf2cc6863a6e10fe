// Golden bytes of the ROS 2 wire layout (plain CDR, little endian) as fastddsgen serialises it:
// guards field order and types against the ROS 2 interface definitions.
#include <geometry_msgs/msg/PoseStampedPubSubTypes.h>
#include <gtest/gtest.h>
#include <visualization_msgs/msg/MarkerPubSubTypes.h>

#include <cstring>
#include <vector>

namespace {

template <typename PubSubT>
std::vector<unsigned char> serialize(typename PubSubT::type& sample) {
  PubSubT type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

void appendU32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void appendF64(std::vector<unsigned char>& out, double v) {
  unsigned char b[8];
  std::memcpy(b, &v, 8);
  out.insert(out.end(), b, b + 8);
}

TEST(WireLayout, PoseStampedIsHeaderThenPoseInRosOrder) {
  geometry_msgs::msg::PoseStamped p;
  p.header().stamp().sec(7);
  p.header().stamp().nanosec(9);
  p.header().frame_id("map");
  p.pose().position().x(1.0);
  p.pose().position().y(2.0);
  p.pose().position().z(3.0);
  p.pose().orientation().w(1.0);
  std::vector<unsigned char> want{0x00, 0x01, 0x00, 0x00};  // CDR_LE encapsulation
  appendU32(want, 7);                                       // stamp.sec
  appendU32(want, 9);                                       // stamp.nanosec
  appendU32(want, 4);                                       // frame_id length incl. NUL
  for (char c : std::string("map")) want.push_back(static_cast<unsigned char>(c));
  want.push_back(0);
  // Doubles align to 8 from the start of the CDR body; the body is at offset 16 here: no padding.
  for (double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}) appendF64(want, v);  // position, orientation x y z w
  EXPECT_EQ(serialize<geometry_msgs::msg::PoseStampedPubSubType>(p), want);
}

TEST(WireLayout, MarkerFieldsInHumbleOrder) {
  visualization_msgs::msg::Marker m;
  m.ns("n");
  m.id(5);
  m.type(visualization_msgs::msg::Marker_Constants::LINE_STRIP);
  m.action(visualization_msgs::msg::Marker_Constants::DELETEALL);
  m.text("T");
  m.mesh_resource("M");
  m.mesh_use_embedded_materials(true);
  auto bytes = serialize<visualization_msgs::msg::MarkerPubSubType>(m);
  // Body (after the 4-byte encapsulation): header {0, 0, "" (len 1)} = 4 + 4 + 4 + 1 -> 13, ns at 16.
  const unsigned char* body = bytes.data() + 4;
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, body + at, 4);
    return v;
  };
  EXPECT_EQ(u32(8), 1U);   // frame_id length (empty string + NUL)
  EXPECT_EQ(u32(16), 2U);  // ns length
  EXPECT_EQ(body[20], 'n');
  EXPECT_EQ(u32(24), 5U);  // id
  EXPECT_EQ(u32(28), 4U);  // type LINE_STRIP
  EXPECT_EQ(u32(32), 3U);  // action DELETEALL
  // pose (7 doubles) at 32+4=36 -> aligned 40 .. 96, scale 96 .. 120, color 4 floats 120 .. 136,
  // lifetime 136 .. 144, frame_locked 144, points length at 148, colors length at 152,
  // texture_resource length at 156 (1), texture: header stamp 164, frame_id len at 172 (1),
  // format len at 180 (1), data len at 188 (0), uv_coordinates len at 192, text len at 196.
  EXPECT_EQ(u32(148), 0U);
  EXPECT_EQ(u32(156), 1U);
  EXPECT_EQ(u32(196), 2U);
  EXPECT_EQ(body[200], 'T');
  EXPECT_EQ(u32(204), 2U);  // mesh_resource
  EXPECT_EQ(body[208], 'M');
  EXPECT_EQ(u32(212), 1U);  // mesh_file.filename length
  EXPECT_EQ(u32(220), 0U);  // mesh_file.data length
  EXPECT_EQ(body[224], 1);  // mesh_use_embedded_materials
  EXPECT_EQ(bytes.size(), 4U + 225U);
}

}  // namespace
