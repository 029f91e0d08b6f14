<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="tr_TR">
<context>
    <name>sb::ChannelPlot</name>
    <message>
        <source>Tick the channels to plot</source>
        <translation>Çizilecek kanalları işaretleyin</translation>
    </message>
    <message>
        <source>Time in seconds</source>
        <translation>Saniye cinsinden zaman</translation>
    </message>
    <message>
        <source>Normalized time</source>
        <translation>Normalize edilmiş zaman</translation>
    </message>
    <message>
        <source>Channels:</source>
        <translation>Kanallar:</translation>
    </message>
    <message>
        <source>No demonstrations loaded.
Open a data folder to plot its channels.</source>
        <translation>Yüklü gösterim yok.
Kanallarını çizmek için bir veri klasörü açın.</translation>
    </message>
    <message>
        <source>Select one or more demonstrations in the list to plot them.</source>
        <translation>Çizmek için listeden bir veya daha fazla gösterim seçin.</translation>
    </message>
    <message>
        <source>Tick at least one channel above to plot it.</source>
        <translation>Çizim için yukarıdan en az bir kanal işaretleyin.</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zaman (sn)</translation>
    </message>
    <message>
        <source>Showing the first %1 of %2 selected demonstrations.</source>
        <translation>Seçilen %2 gösterimin ilk %1 tanesi gösteriliyor.</translation>
    </message>
    <message>
        <source>%1 ± σ</source>
        <translation>%1 ± σ</translation>
    </message>
    <message>
        <source>%1 mean</source>
        <translation>%1 ortalaması</translation>
    </message>
</context>
<context>
    <name>sb::DemoTableModel</name>
    <message>
        <source>%1
from %2</source>
        <translation>%1
kaynak: %2</translation>
    </message>
    <message>
        <source>Demonstration</source>
        <translation>Gösterim</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Örnekler</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Süre (sn)</translation>
    </message>
</context>
<context>
    <name>sb::DemonstrationsPanel</name>
    <message>
        <source>Filter by id…</source>
        <translation>Kimliğe göre filtrele…</translation>
    </message>
    <message numerus="yes">
        <source>%n demo(s)</source>
        <translation>
            <numerusform>%n gösterim</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
</context>
<context>
    <name>sb::LabelDelegate</name>
    <message>
        <source>label, or empty to clear</source>
        <translation>etiket; temizlemek için boş bırakın</translation>
    </message>
</context>
<context>
    <name>sb::LogView</name>
    <message>
        <source>Messages from imports and project operations appear here.</source>
        <translation>İçe aktarma ve proje işlemlerinin iletileri burada görünür.</translation>
    </message>
    <message>
        <source>warning: </source>
        <translation>uyarı: </translation>
    </message>
    <message>
        <source>error: </source>
        <translation>hata: </translation>
    </message>
</context>
<context>
    <name>sb::LossChart</name>
    <message>
        <source>Total loss</source>
        <translation>Toplam kayıp</translation>
    </message>
    <message>
        <source>VQ loss</source>
        <translation>VQ kaybı</translation>
    </message>
    <message>
        <source>Coloured: running (as the job rows) · black: selected · grey: finished</source>
        <translation>Renkli: çalışıyor (iş satırlarındaki gibi) · siyah: seçilen · gri: bitti</translation>
    </message>
    <message>
        <source>Iteration</source>
        <translation>Yineleme</translation>
    </message>
</context>
<context>
    <name>sb::MainWindow</name>
    <message>
        <source>Demonstrations</source>
        <translation>Gösterimler</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Günlük</translation>
    </message>
    <message>
        <source>Ready. Open a data folder or drop one onto the window.</source>
        <translation>Hazır. Bir veri klasörü açın ya da pencereye sürükleyip bırakın.</translation>
    </message>
    <message>
        <source>An import is already running; wait for it to finish.</source>
        <translation>Zaten bir içe aktarma sürüyor; bitmesini bekleyin.</translation>
    </message>
    <message>
        <source>Importing %1 …</source>
        <translation>%1 içe aktarılıyor …</translation>
    </message>
    <message>
        <source>Nothing was imported from %1.</source>
        <translation>%1 konumundan hiçbir şey içe aktarılamadı.</translation>
    </message>
    <message>
        <source>Import failed: see the problem list.</source>
        <translation>İçe aktarma başarısız: sorun listesine bakın.</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n demonstration(s)</source>
        <translation>
            <numerusform>%n gösterim içe aktarıldı</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n kanal</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 from %2 in %3 s.</source>
        <translation>%1 (kaynak: %2, %3 sn).</translation>
    </message>
    <message>
        <source>See View › Import problems for the full list.</source>
        <translation>Tam liste için Görünüm › İçe aktarma sorunları menüsüne bakın.</translation>
    </message>
    <message>
        <source>New project.</source>
        <translation>Yeni proje.</translation>
    </message>
    <message>
        <source>Could not open the project: see the problem list.</source>
        <translation>Proje açılamadı: sorun listesine bakın.</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Proje açıldı: %1.</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>Projeyi kaydet</translation>
    </message>
    <message>
        <source>The project could not be saved:
%1</source>
        <translation>Proje kaydedilemedi:
%1</translation>
    </message>
    <message>
        <source>Saved project %1.</source>
        <translation>Proje kaydedildi: %1.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 kaydedildi</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Kaydedilmemiş değişiklikler</translation>
    </message>
    <message>
        <source>The project has changed since it was last saved. Save it first?</source>
        <translation>Proje son kaydedildiğinden beri değişti. Önce kaydedilsin mi?</translation>
    </message>
    <message>
        <source>Untitled project</source>
        <translation>Adsız proje</translation>
    </message>
    <message>
        <source>%1[*] — skillbench</source>
        <translation>%1[*] — skillbench</translation>
    </message>
    <message>
        <source>skillbench projects (*.%1);;All files (*)</source>
        <translation>skillbench projeleri (*.%1);;Tüm dosyalar (*)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Görünüm</translation>
    </message>
    <message>
        <source>Import &amp;problems…</source>
        <translation>İçe aktarma &amp;sorunları…</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Araçlar</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Ayarlar…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Yardım</translation>
    </message>
    <message>
        <source>&amp;About skillbench</source>
        <translation>skillbench &amp;hakkında</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>&amp;Qt hakkında</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Dosya</translation>
    </message>
    <message>
        <source>Open data &amp;folder…</source>
        <translation>Veri &amp;klasörü aç…</translation>
    </message>
    <message>
        <source>Open data f&amp;ile…</source>
        <translation>Veri d&amp;osyası aç…</translation>
    </message>
    <message>
        <source>&amp;New project</source>
        <translation>&amp;Yeni proje</translation>
    </message>
    <message>
        <source>&amp;Open project…</source>
        <translation>&amp;Proje aç…</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>Projeyi kayd&amp;et</translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation>Projeyi &amp;farklı kaydet…</translation>
    </message>
    <message>
        <source>&amp;Recent</source>
        <translation>&amp;Son kullanılanlar</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Çıkış</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(yok)</translation>
    </message>
    <message>
        <source>Projects</source>
        <translation>Projeler</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Veriler</translation>
    </message>
    <message>
        <source>Clear recent</source>
        <translation>Listeyi temizle</translation>
    </message>
    <message>
        <source>%1 no longer exists; removed from the recent list.</source>
        <translation>%1 artık yok; son kullanılanlar listesinden çıkarıldı.</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Proje aç</translation>
    </message>
    <message>
        <source>Open data folder</source>
        <translation>Veri klasörü aç</translation>
    </message>
    <message>
        <source>Open data file</source>
        <translation>Veri dosyası aç</translation>
    </message>
    <message>
        <source>Demonstrations (*.csv *.tsv *.txt *.json *.npy);;All files (*)</source>
        <translation>Gösterimler (*.csv *.tsv *.txt *.json *.npy);;Tüm dosyalar (*)</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Projeyi farklı kaydet</translation>
    </message>
    <message>
        <source>The new language will be used after a restart.</source>
        <translation>Yeni dil, yeniden başlatıldıktan sonra kullanılacak.</translation>
    </message>
    <message>
        <source>About skillbench</source>
        <translation>skillbench hakkında</translation>
    </message>
    <message>
        <source>&lt;h3&gt;skillbench %1&lt;/h3&gt;&lt;p&gt;A workbench for robot learning from demonstration: discover the skills in unlabeled demonstrations with VQ-CNMP models, label them, and plan with them.&lt;/p&gt;&lt;p&gt;Built with Qt %2.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;skillbench %1&lt;/h3&gt;&lt;p&gt;Gösterimden robot öğrenmesi için bir çalışma ortamı: etiketsiz gösterimlerdeki becerileri VQ-CNMP modelleriyle keşfedin, etiketleyin ve onlarla plan yapın.&lt;/p&gt;&lt;p&gt;Qt %2 ile derlendi.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Several items were dropped; only %1 is imported.</source>
        <translation>Birden çok öğe bırakıldı; yalnızca %1 içe aktarılıyor.</translation>
    </message>
    <message>
        <source>A discovery is running; cancel it before loading other data.</source>
        <translation>Bir keşif çalışıyor; başka veri yüklemeden önce iptal edin.</translation>
    </message>
    <message>
        <source>Skills</source>
        <translation>Beceriler</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>Eğitim</translation>
    </message>
    <message>
        <source>Discovery is running</source>
        <translation>Keşif çalışıyor</translation>
    </message>
    <message>
        <source>Discovery is running — stop it?
Finished runs are kept; Start continues from them.</source>
        <translation>Keşif çalışıyor — durdurulsun mu?
Biten koşular saklanır; Başlat onlardan devam eder.</translation>
    </message>
    <message>
        <source>Discovery stopped after %1 ms; %2 finished runs are kept in %3.</source>
        <translation>Keşif %1 ms içinde durduruldu; biten %2 koşu %3 içinde saklanıyor.</translation>
    </message>
    <message>
        <source>Clustering against %1:
%2</source>
        <translation>%1 ile kümeleme karşılaştırması:
%2</translation>
    </message>
    <message numerus="yes">
        <source>Loaded %n discovered skill(s) from %1.</source>
        <translation>
            <numerusform>%1 konumundan keşfedilen %n beceri yüklendi.</numerusform>
        </translation>
    </message>
    <message>
        <source>The discovered skills were not loaded: %1</source>
        <translation>Keşfedilen beceriler yüklenemedi: %1</translation>
    </message>
    <message>
        <source>Skill %1</source>
        <translation>Beceri %1</translation>
    </message>
    <message>
        <source>New from built-in &amp;kitchen</source>
        <translation>Yerleşik &amp;mutfaktan yeni</translation>
    </message>
    <message>
        <source>&amp;Export labels…</source>
        <translation>Etiketleri &amp;dışa aktar…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>Dü&amp;zen</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Geri al</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Yinele</translation>
    </message>
    <message>
        <source>The labels were not loaded: %1</source>
        <translation>Etiketler yüklenmedi: %1</translation>
    </message>
    <message numerus="yes">
        <source>Dropped %n label(s) that no longer match a discovered skill.</source>
        <translation>
            <numerusform>Keşfedilen hiçbir beceriyle artık eşleşmeyen %n etiket atıldı.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export labels</source>
        <translation>Etiketleri dışa aktar</translation>
    </message>
    <message>
        <source>The labels could not be exported:
%1</source>
        <translation>Etiketler dışa aktarılamadı:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n label(s) to %1.</source>
        <translation>
            <numerusform>%n etiket %1 dosyasına aktarıldı.</numerusform>
        </translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation>JSON dosyaları (*.json);;Tüm dosyalar (*)</translation>
    </message>
    <message>
        <source>Skill %1 cannot be replayed: %2</source>
        <translation>Beceri %1 oynatılamıyor: %2</translation>
    </message>
    <message>
        <source>&amp;Camera</source>
        <translation>&amp;Kamera</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>Ö&amp;n</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>Ü&amp;st</translation>
    </message>
    <message>
        <source>&amp;Left</source>
        <translation>S&amp;ol</translation>
    </message>
    <message>
        <source>&amp;Right</source>
        <translation>S&amp;ağ</translation>
    </message>
    <message>
        <source>R&amp;eset</source>
        <translation>Sı&amp;fırla</translation>
    </message>
    <message>
        <source>A robot is being loaded; wait for it to finish.</source>
        <translation>Bir robot yükleniyor; bitmesini bekleyin.</translation>
    </message>
    <message>
        <source>the bundled UR10</source>
        <translation>yerleşik UR10</translation>
    </message>
    <message>
        <source>The robot was not loaded: %1</source>
        <translation>Robot yüklenmedi: %1</translation>
    </message>
    <message>
        <source>The robot was not loaded; see the Log.</source>
        <translation>Robot yüklenmedi; Günlüğe bakın.</translation>
    </message>
    <message numerus="yes">
        <source>Robot %1 loaded from %2 in %3 s; %n link error(s).</source>
        <translation>
            <numerusform>Robot %1, %2 dosyasından %3 sn içinde yüklendi; %n bağ hatası.</numerusform>
        </translation>
    </message>
    <message>
        <source>Load robot</source>
        <translation>Robot yükle</translation>
    </message>
    <message>
        <source>Robots (*.urdf *.xml);;All files (*)</source>
        <translation>Robotlar (*.urdf *.xml);;Tüm dosyalar (*)</translation>
    </message>
    <message>
        <source>&amp;Load robot (URDF)…</source>
        <translation>&amp;Robot yükle (URDF)…</translation>
    </message>
    <message>
        <source>Use bundled &amp;UR10</source>
        <translation>Yerleşik &amp;UR10 kullan</translation>
    </message>
</context>
<context>
    <name>sb::ProblemTableModel</name>
    <message>
        <source>%1 (field &apos;%2&apos;)</source>
        <translation>%1 (alan &apos;%2&apos;)</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Hata</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Uyarı</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tür</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Dosya</translation>
    </message>
    <message>
        <source>Line:column</source>
        <translation>Satır:sütun</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>İleti</translation>
    </message>
</context>
<context>
    <name>sb::ProblemsDialog</name>
    <message>
        <source>Import problems</source>
        <translation>İçe aktarma sorunları</translation>
    </message>
    <message>
        <source>Copy all</source>
        <translation>Tümünü kopyala</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n hata</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n uyarı</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n demonstration(s) loaded</source>
        <translation>
            <numerusform>%n gösterim yüklendi</numerusform>
        </translation>
    </message>
    <message>
        <source>Importing &lt;b&gt;%1&lt;/b&gt;: %2, %3, %4. Each file with an error was skipped entirely.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; içe aktarımı: %2, %3, %4. Hata içeren her dosya bütünüyle atlandı.</translation>
    </message>
</context>
<context>
    <name>sb::RobotStatusStrip</name>
    <message>
        <source>no joint to move from %1 to %2: the gripper marker stands in</source>
        <translation>%1 ile %2 arasında hareket edecek eklem yok: yerine tutucu işareti gösteriliyor</translation>
    </message>
    <message>
        <source>no chain to a tip (%1): the gripper marker stands in</source>
        <translation>uca giden zincir yok (%1): yerine tutucu işareti gösteriliyor</translation>
    </message>
    <message>
        <source>Details…</source>
        <translation>Ayrıntılar…</translation>
    </message>
    <message>
        <source>Robot model status</source>
        <translation>Robot modeli durumu</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Bağ</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Durum</translation>
    </message>
    <message>
        <source>Robot: loading %1…</source>
        <translation>Robot: %1 yükleniyor…</translation>
    </message>
    <message numerus="yes">
        <source>%n link(s) with errors</source>
        <translation>
            <numerusform>%n bağda hata var</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n link(s) with warnings</source>
        <translation>
            <numerusform>%n bağda uyarı var</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>all %n link(s) loaded</source>
        <translation>
            <numerusform>%n bağın tümü yüklendi</numerusform>
        </translation>
    </message>
    <message>
        <source>the last robot file could not be loaded</source>
        <translation>son robot dosyası yüklenemedi</translation>
    </message>
    <message>
        <source>none</source>
        <translation>yok</translation>
    </message>
    <message>
        <source>Robot: %1 (bundled)</source>
        <translation>Robot: %1 (yerleşik)</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Robot: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; from %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;, %2 dosyasından</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>Yüklenmedi: %1</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>Tamam</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n uyarı</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n hata</numerusform>
        </translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Hata: %1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Uyarı: %1</translation>
    </message>
</context>
<context>
    <name>sb::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Ayarlar</translation>
    </message>
    <message>
        <source>System default (%1)</source>
        <translation>Sistem varsayılanı (%1)</translation>
    </message>
    <message>
        <source>A new language takes effect when skillbench is restarted.</source>
        <translation>Yeni dil, skillbench yeniden başlatıldığında etkinleşir.</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Dil:</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Add &amp;folder…</source>
        <translation>&amp;Klasör ekle…</translation>
    </message>
    <message>
        <source>A folder whose subfolders are packages, e.g. a workspace&apos;s src</source>
        <translation>Alt klasörleri paket olan bir klasör, ör. bir çalışma alanının src klasörü</translation>
    </message>
    <message>
        <source>Folder of packages</source>
        <translation>Paketler klasörü</translation>
    </message>
    <message>
        <source>Add &amp;package…</source>
        <translation>&amp;Paket ekle…</translation>
    </message>
    <message>
        <source>One package folder, named after the folder (edit the part before = to rename it)</source>
        <translation>Adını klasörden alan tek bir paket klasörü (yeniden adlandırmak için = işaretinden önceki kısmı düzenleyin)</translation>
    </message>
    <message>
        <source>Package folder</source>
        <translation>Paket klasörü</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;Kaldır</translation>
    </message>
    <message>
        <source>&amp;Package search paths:</source>
        <translation>Paket &amp;arama yolları:</translation>
    </message>
    <message>
        <source>Meshes named &lt;tt&gt;package://NAME/…&lt;/tt&gt; are looked up here, in this order, then in ROS_PACKAGE_PATH. An entry is a folder whose subfolders are packages (as in ROS_PACKAGE_PATH: the folder NAME inside it), or &lt;tt&gt;NAME=DIR&lt;/tt&gt; for one package whose folder has another name. Double-click an entry to edit it. The robot is reloaded when the list changes.</source>
        <translation>&lt;tt&gt;package://NAD/…&lt;/tt&gt; adlı ağlar önce burada, bu sırayla, sonra ROS_PACKAGE_PATH içinde aranır. Bir girdi, alt klasörleri paket olan bir klasördür (ROS_PACKAGE_PATH gibi: içindeki NAD klasörü) ya da klasörü başka adda olan tek bir paket için &lt;tt&gt;NAD=KLASÖR&lt;/tt&gt;. Bir girdiyi düzenlemek için çift tıklayın. Liste değişince robot yeniden yüklenir.</translation>
    </message>
</context>
<context>
    <name>sb::SkillTableModel</name>
    <message>
        <source>Skill %1 (code %2 of the selected model)
%3</source>
        <translation>Beceri %1 (seçilen modelin %2 numaralı kodu)
%3</translation>
    </message>
    <message>
        <source>Skill</source>
        <translation>Beceri</translation>
    </message>
    <message>
        <source>Demos</source>
        <translation>Gösterimler</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Etiket</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Kaynak</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>Güven</translation>
    </message>
    <message>
        <source>label skill %1 as %2</source>
        <translation>%1 becerisini %2 olarak etiketle</translation>
    </message>
    <message>
        <source>clear the label of skill %1</source>
        <translation>%1 becerisinin etiketini temizle</translation>
    </message>
    <message>
        <source>Labeled by %1 (%2) on %3</source>
        <translation>Etiketleyen: %1 (%2), %3</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>bilinmiyor</translation>
    </message>
</context>
<context>
    <name>sb::SkillsPanel</name>
    <message numerus="yes">
        <source>%n skill(s) from K = %1, seed %2 (%3 %4)</source>
        <translation>
            <numerusform>K = %1, tohum %2 ile %n beceri (%3 %4)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n skill(s)</source>
        <translation>
            <numerusform>%n beceri</numerusform>
        </translation>
    </message>
    <message>
        <source>No skills yet: run a discovery in the Training panel.</source>
        <translation>Henüz beceri yok: Eğitim panelinde bir keşif çalıştırın.</translation>
    </message>
    <message>
        <source>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: label the selected skill&lt;br&gt;&lt;b&gt;Enter&lt;/b&gt;: next unlabeled · &lt;b&gt;Delete&lt;/b&gt;: clear · double-click: type a label</source>
        <translation>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: seçili beceriyi etiketle&lt;br&gt;&lt;b&gt;Enter&lt;/b&gt;: sonraki etiketsiz · &lt;b&gt;Delete&lt;/b&gt;: temizle · çift tıklama: etiket yaz</translation>
    </message>
</context>
<context>
    <name>sb::StartView</name>
    <message>
        <source>Open data folder…</source>
        <translation>Veri klasörü aç…</translation>
    </message>
    <message>
        <source>Open project…</source>
        <translation>Proje aç…</translation>
    </message>
    <message>
        <source>&lt;p&gt;Load demonstrations to see the kitchen, the robot and the demonstrations&apos; paths in 3D, with a timeline to play them back.&lt;/p&gt;&lt;p&gt;Open a folder of demonstrations (&lt;b&gt;File › Open data folder…&lt;/b&gt;), a single data file or a saved project, or make demonstrations with &lt;b&gt;File › New from built-in kitchen&lt;/b&gt;. You can also drop a folder or a file onto this window.&lt;/p&gt;&lt;p style=&quot;color:gray&quot;&gt;Supported: CSV/TSV (one demo per file, or a demo-id column), JSON and NumPy .npy.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Mutfağı, robotu ve gösterimlerin yollarını, onları oynatmak için bir zaman çizelgesiyle birlikte 3B olarak görmek için gösterimleri yükleyin.&lt;/p&gt;&lt;p&gt;Bir gösterim klasörü (&lt;b&gt;Dosya › Veri klasörü aç…&lt;/b&gt;), tek bir veri dosyası ya da kayıtlı bir proje açın veya &lt;b&gt;Dosya › Yerleşik mutfaktan yeni&lt;/b&gt; ile gösterimler oluşturun. Bu pencereye bir klasör ya da dosya da bırakabilirsiniz.&lt;/p&gt;&lt;p style=&quot;color:gray&quot;&gt;Desteklenenler: CSV/TSV (dosya başına bir gösterim ya da bir gösterim kimliği sütunu), JSON ve NumPy .npy.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>sb::Timeline</name>
    <message>
        <source>Loop</source>
        <translation>Döngü</translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation>Oynat / duraklat (Boşluk)</translation>
    </message>
    <message>
        <source>Time (Left / Right: one sample)</source>
        <translation>Zaman (Sol / Sağ: bir örnek)</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Oynatma hızı</translation>
    </message>
</context>
<context>
    <name>sb::TrainingPanel</name>
    <message>
        <source>Load demonstrations, then press Start to discover their skills.</source>
        <translation>Gösterimleri yükleyin, ardından becerilerini keşfetmek için Başlat&apos;a basın.</translation>
    </message>
    <message>
        <source>The channels the models learn from</source>
        <translation>Modellerin öğrendiği kanallar</translation>
    </message>
    <message>
        <source>Skill-space sizes K to try, separated by commas. Discovery estimates the number of skills from the runs of all sizes.</source>
        <translation>Denenecek beceri uzayı boyutları K, virgülle ayrılmış. Keşif, beceri sayısını tüm boyutların koşularından tahmin eder.</translation>
    </message>
    <message>
        <source>Training runs per size, each from a different random start</source>
        <translation>Boyut başına eğitim koşusu, her biri farklı bir rastgele başlangıçtan</translation>
    </message>
    <message>
        <source>all cores</source>
        <translation>tüm çekirdekler</translation>
    </message>
    <message>
        <source>Runs trained side by side, one per worker thread</source>
        <translation>Yan yana eğitilen koşular, iş parçacığı başına bir tane</translation>
    </message>
    <message>
        <source>Jobs:</source>
        <translation>İşler:</translation>
    </message>
    <message>
        <source>Batch:</source>
        <translation>Yığın:</translation>
    </message>
    <message>
        <source>Learning rate:</source>
        <translation>Öğrenme oranı:</translation>
    </message>
    <message>
        <source>Latent size:</source>
        <translation>Gizli boyut:</translation>
    </message>
    <message>
        <source>First seed:</source>
        <translation>İlk tohum:</translation>
    </message>
    <message>
        <source>Advanced</source>
        <translation>Gelişmiş</translation>
    </message>
    <message>
        <source>Channels:</source>
        <translation>Kanallar:</translation>
    </message>
    <message>
        <source>Sizes (K):</source>
        <translation>Boyutlar (K):</translation>
    </message>
    <message>
        <source>Seeds:</source>
        <translation>Tohumlar:</translation>
    </message>
    <message>
        <source>Iterations:</source>
        <translation>Yinelemeler:</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Başlat</translation>
    </message>
    <message>
        <source>Train the runs and select the model that found the skills</source>
        <translation>Koşuları eğit ve becerileri bulan modeli seç</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>İptal</translation>
    </message>
    <message>
        <source>Stop; finished runs are kept, and Start continues from them</source>
        <translation>Durdur; biten koşular saklanır ve Başlat onlardan devam eder</translation>
    </message>
    <message numerus="yes">
        <source>Press Start to discover the skills in the %n demonstration(s).</source>
        <translation>
            <numerusform>%n gösterimdeki becerileri keşfetmek için Başlat&apos;a basın.</numerusform>
        </translation>
    </message>
    <message>
        <source>Sizes: give whole numbers separated by commas, e.g. 3,5,10,20.</source>
        <translation>Boyutlar: virgülle ayrılmış tam sayılar girin, ör. 3,5,10,20.</translation>
    </message>
    <message>
        <source>Sizes: &apos;%1&apos; is not a positive whole number.</source>
        <translation>Boyutlar: &apos;%1&apos; pozitif bir tam sayı değil.</translation>
    </message>
    <message>
        <source>Tick at least one channel.</source>
        <translation>En az bir kanal işaretleyin.</translation>
    </message>
    <message>
        <source>Settings: %1.</source>
        <translation>Ayarlar: %1.</translation>
    </message>
    <message>
        <source>No clustering metrics: %1</source>
        <translation>Kümeleme ölçütleri yok: %1</translation>
    </message>
    <message>
        <source>There is no folder to write the discovery to.</source>
        <translation>Keşfin yazılacağı bir klasör yok.</translation>
    </message>
    <message>
        <source>Continuing the discovery in %1: %2 of %3 runs are done.</source>
        <translation>%1 içindeki keşfe devam ediliyor: %3 koşudan %2 tanesi bitti.</translation>
    </message>
    <message numerus="yes">
        <source>Discovering skills: %n run(s), results in %1.</source>
        <translation>
            <numerusform>Beceriler keşfediliyor: %n koşu, sonuçlar %1 içinde.</numerusform>
        </translation>
    </message>
    <message>
        <source>Training in %1</source>
        <translation>Eğitim sürüyor: %1</translation>
    </message>
    <message>
        <source>Run K = %1, seed %2: total loss %3, %4 of %1 codes used (%5 s).</source>
        <translation>Koşu K = %1, tohum %2: toplam kayıp %3, %1 koddan %4 tanesi kullanıldı (%5 sn).</translation>
    </message>
    <message>
        <source>Stopping …</source>
        <translation>Durduruluyor …</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Durduruldu</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Başarısız</translation>
    </message>
    <message>
        <source>Discovery failed: %1</source>
        <translation>Keşif başarısız: %1</translation>
    </message>
    <message>
        <source>Stopped: %1 of %2 runs finished, kept in %3. Start continues from them.</source>
        <translation>Durduruldu: %2 koşudan %1 tanesi bitti, %3 içinde saklanıyor. Başlat onlardan devam eder.</translation>
    </message>
    <message>
        <source>Done in %1</source>
        <translation>%1 içinde bitti</translation>
    </message>
    <message numerus="yes">
        <source>Found %n skill(s); results in %1.</source>
        <translation>
            <numerusform>%n beceri bulundu; sonuçlar %1 içinde.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::TrainingProgress</name>
    <message>
        <source>Idle</source>
        <translation>Boşta</translation>
    </message>
    <message>
        <source>Progress:</source>
        <translation>İlerleme:</translation>
    </message>
    <message>
        <source>Job %1: waiting</source>
        <translation>İş %1: bekliyor</translation>
    </message>
    <message>
        <source>Job %1: K = %2, seed %3</source>
        <translation>İş %1: K = %2, tohum %3</translation>
    </message>
    <message>
        <source>Self-supervised model</source>
        <translation>Öz denetimli model</translation>
    </message>
    <message>
        <source>Job %1: done</source>
        <translation>İş %1: bitti</translation>
    </message>
    <message>
        <source>Self-supervised retraining · ETA %1</source>
        <translation>Öz denetimli yeniden eğitim · kalan süre %1</translation>
    </message>
    <message>
        <source>Run %1/%2 · ETA %3</source>
        <translation>Koşu %1/%2 · kalan süre %3</translation>
    </message>
</context>
</TS>
