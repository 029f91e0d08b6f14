<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata for software centres. -->
<component type="desktop-application">
  <id>io.skillbench.Skillbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>skillbench</name>
  <summary>Discover and use robot skills learned from demonstrations</summary>
  <summary xml:lang="tr">Gösterimlerden öğrenilen robot becerilerini keşfedin ve kullanın</summary>
  <description>
    <p>
      skillbench is a workbench for robot learning from demonstration. It loads unlabeled
      demonstrations, discovers the skills in them with VQ-CNMP models trained in the
      background, lets you label each skill, and assembles plans from the labeled skills.
    </p>
    <p xml:lang="tr">
      skillbench, gösterimden robot öğrenmesi için bir çalışma ortamıdır. Etiketsiz gösterimleri
      yükler, arka planda eğitilen VQ-CNMP modelleriyle içlerindeki becerileri keşfeder, her
      beceriyi etiketlemenizi sağlar ve etiketli becerilerden planlar oluşturur.
    </p>
    <p>Everything the window does can also be done from the command line with skillbench-cli.</p>
  </description>
  <launchable type="desktop-id">skillbench.desktop</launchable>
  <url type="homepage">https://example.invalid/skillbench</url>
  <developer_name>The skillbench developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <provides>
    <binary>skillbench</binary>
    <binary>skillbench-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First version: importing demonstrations, the demonstration list and channel plot.</p>
      </description>
    </release>
  </releases>
</component>
