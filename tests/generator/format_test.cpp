// The description's format is told from its content, whatever the file is called: a URDF named
// .xml or .txt is read as URDF, a YAML named .urdf as YAML, an XML file of another kind is refused
// with the element it found.
#include <doctest/doctest.h>

#include <string>

#include "description/format.hpp"
#include "description/load.hpp"
#include "error.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using description::detect_format;
using description::Format;

namespace {

std::string error_of(const std::string& path) {
  try {
    description::load(path);
  } catch (const DescriptionError& e) {
    return e.what();
  }
  FAIL_CHECK("loaded without an error");
  return "";
}

}  // namespace

TEST_CASE("the format comes from the content: the root element, or YAML where the file is not XML") {
  CHECK(detect_format("a.yaml", "name: x\n") == Format::yaml);
  CHECK(detect_format("a.urdf", "name: x\n") == Format::yaml);
  CHECK(detect_format("a.yaml", "<robot name=\"r\"/>") == Format::urdf);
  CHECK(detect_format("a", "\xEF\xBB\xBF  <?xml version=\"1.0\"?>\n<!-- c -->\n<robot name=\"r\"/>") == Format::urdf);
  CHECK(detect_format("a.xml", "<mujoco model=\"m\"/>") == Format::mjcf);
  CHECK(detect_format("a.urdf", "<sdf version=\"1.7\"/>") == Format::sdf);
  // xacro: an element or an attribute of its namespace, at any depth; the namespace declared alone
  // (xacro keeps it in the URDF it writes) and ${...} in a name are plain URDF.
  CHECK(detect_format("a.urdf", "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"r\"/>") == Format::urdf);
  CHECK(detect_format("a.urdf", "<robot name=\"${x}\"><link name=\"$(arg a)\"/></robot>") == Format::urdf);
  CHECK(detect_format("a.urdf", "<robot name=\"r\"><link name=\"a\"><visual><xacro:insert_block name=\"v\"/></visual></link></robot>") ==
        Format::xacro);
  CHECK(detect_format("a.urdf", "<robot name=\"r\"><link name=\"a\"/><link xacro:if=\"1\" name=\"b\"/></robot>") == Format::xacro);
  // An empty file is told by its name, so that the message says what was expected.
  CHECK(detect_format("a.urdf", " \n") == Format::urdf);
  CHECK(detect_format("a.xacro", "") == Format::xacro);
  CHECK(detect_format("a.yml", "") == Format::yaml);
}

TEST_CASE("a vendor URDF under any name loads as URDF; XML of another kind is refused at its root element") {
  eomgen::testing::Scratch scratch;
  const std::string urdf = testing::read_text(testing::urdf_path("double_pendulum"));
  const model::Model as_xml = description::load(scratch.write("double_pendulum.xml", urdf));
  const model::Model as_txt = description::load(scratch.write("double_pendulum.txt", urdf));
  CHECK(as_xml.format.rfind("URDF", 0) == 0);
  CHECK(as_txt.dof() == as_xml.dof());
  CHECK(as_xml.dof() == 2);

  const std::string path = scratch.write("scene.urdf", "<?xml version=\"1.0\"?>\n\n  <scene name=\"s\"/>\n");
  const std::string message = error_of(path);
  CHECK(message == path + ":3:3: unknown description format: expected a <robot> (URDF or xacro), <mujoco> (MJCF) or <sdf> element "
                          "at the top, found <scene>");
  CHECK(error_of(scratch.write("broken.urdf", "<robot name=\"r\">")).rfind(scratch.dir.string(), 0) == 0);
}
