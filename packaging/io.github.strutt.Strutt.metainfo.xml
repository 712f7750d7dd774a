<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of the Strutt desktop app (validate: appstreamcli validate - -no-net). -->
<component type="desktop-application">
  <id>io.github.strutt.Strutt</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Strutt</name>
  <summary>Parametric stability and dynamics of spur gear pairs with tooth friction</summary>
  <developer id="io.github.strutt">
    <name>Strutt developers</name>
  </developer>
  <description>
    <p>
      Strutt computes where a spur gear pair with tooth friction goes parametrically unstable
      and how it then vibrates. It implements the translational-rotational model of Liu and
      Parker: per-tooth-pair mesh stiffness with the friction bending factor, friction moments,
      contact loss and backlash, Floquet stability of the periodic equations of motion and the
      multiple-scales instability boundaries.
    </p>
    <p>Features:</p>
    <ul>
      <li>Edit every gear, mesh, friction, damping and load parameter with units, allowed ranges and undo</li>
      <li>Stability (Strutt) charts over the mesh frequency or any scene parameter, computed in the background</li>
      <li>Export of every view as PNG, SVG or CSV</li>
      <li>Autosave and recovery after a crash</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.strutt.Strutt.desktop</launchable>
  <provides>
    <binary>strutt</binary>
    <binary>strutt-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>gear</keyword>
    <keyword>Floquet</keyword>
    <keyword>stability</keyword>
    <keyword>friction</keyword>
  </keywords>
  <url type="homepage">https://github.com/strutt/strutt</url>
  <screenshots>
    <screenshot type="default">
      <caption>The stability chart of the Liu and Parker gear pair with friction</caption>
      <image>https://raw.githubusercontent.com/strutt/strutt/main/docs/images/strutt-main-window.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: scene editor, stability charts, result views, export.</p>
      </description>
    </release>
  </releases>
</component>
