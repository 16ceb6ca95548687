<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>Euler Fillet</name>
  <description>Rounds polyline and sketch corners with curvature-continuous (G2) fillets built from Euler (clothoid-like) Bezier and B-spline curves, and draws curvature combs to inspect them.</description>
  <version>0.1.0</version>
  <date>2026-12-14</date>
  <maintainer email="maintainers@users.noreply.github.com">Euler Fillet developers</maintainer>
  <license file="LICENSE">LGPL-2.1-or-later</license>
  <icon>icons/EulerFillet.svg</icon>
  <freecadmin>0.20</freecadmin>
  <depend type="python">numpy</depend>
  <tag>fillet</tag>
  <tag>curvature</tag>
  <tag>G2</tag>
  <tag>sketch</tag>
  <tag>B-spline</tag>

  <content>
    <workbench>
      <name>Euler Fillet</name>
      <classname>EulerFilletWorkbench</classname>
      <subdirectory>./</subdirectory>
      <icon>icons/EulerFillet.svg</icon>
      <freecadmin>0.20</freecadmin>
      <depend type="python">numpy</depend>
    </workbench>
  </content>
</package>
