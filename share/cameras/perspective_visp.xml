<?xml version="1.0"?>
<!-- The perspective preset's intrinsics as a ViSP calibration file (vpXmlParserCamera). -->
<root>
  <camera>
    <name>vmnav-perspective</name>
    <image_width>640</image_width>
    <image_height>480</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>421.5</px>
      <py>421.5</py>
      <u0>319.5</u0>
      <v0>239.5</v0>
    </model>
  </camera>
</root>
