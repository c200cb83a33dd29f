<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.lpgnrmm.lpg</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>LPG</name>
  <summary>Load profiles of non-road mobile machinery</summary>
  <summary xml:lang="de">Lastprofile mobiler Arbeitsmaschinen</summary>
  <description>
    <p>
      LPG, the Load Profile Generator, turns a plan of operational tasks of a machine — boom lift,
      arm lower, swing, drive, wait — into load profiles: angle, velocity and acceleration of every
      joint and force, pressure and power at every actuator over time.
    </p>
    <p>
      It covers material handlers, forest forwarders, excavators, wheel loaders, tractors and
      forklifts, shows the curves in live charts while the plan is edited, and exports CSV reports
      for powertrain and electrification studies. The method follows the Load Profile Generator of
      Forschungszentrum Jülich and Technische Hochschule Mittelhessen.
    </p>
    <p xml:lang="de">
      LPG, der Lastprofilgenerator, erzeugt aus einem Plan von Arbeitsaufgaben einer Maschine
      Lastprofile: Winkel, Geschwindigkeit und Beschleunigung jedes Gelenks sowie Kraft, Druck und
      Leistung jedes Aktors über der Zeit.
    </p>
  </description>
  <launchable type="desktop-id">org.lpgnrmm.lpg.desktop</launchable>
  <url type="homepage">https://example.org/lpg</url>
  <developer_name>LPG developers</developer_name>
  <provides>
    <binary>lpg</binary>
    <binary>lpg-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <screenshots>
    <screenshot type="default">
      <caption>The plan editor with the material-handler cycle</caption>
      <image>https://example.org/lpg/screenshots/main-window.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: six machine types, plan editor, live charts, CSV reports.</p>
      </description>
    </release>
  </releases>
</component>
