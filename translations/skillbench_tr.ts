<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="tr_TR">
<context>
    <name>QObject</name>
    <message>
        <source>3D view › play or pause the replay</source>
        <translation>3B görünüm › oynatmayı başlat veya duraklat</translation>
    </message>
    <message>
        <source>Skills › label the selected skill with entry 1–9, 10</source>
        <translation>Beceriler › seçili beceriyi 1–9, 10. girdiyle etiketle</translation>
    </message>
    <message>
        <source>Skills › next unlabeled skill</source>
        <translation>Beceriler › sonraki etiketsiz beceri</translation>
    </message>
    <message>
        <source>Skills › clear the label</source>
        <translation>Beceriler › etiketi sil</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Klavye kısayolları</translation>
    </message>
</context>
<context>
    <name>sb::AuthorPanel</name>
    <message>
        <source>Kitchen</source>
        <translation>Mutfak</translation>
    </message>
    <message>
        <source>&amp;Place</source>
        <translation>&amp;Yerleştir</translation>
    </message>
    <message>
        <source>Put the object at a free spot in the region (or in the gripper)</source>
        <translation>Nesneyi bölgede boş bir yere (ya da tutucuya) koy</translation>
    </message>
    <message>
        <source>in</source>
        <translation>yeri:</translation>
    </message>
    <message>
        <source>Object:</source>
        <translation>Nesne:</translation>
    </message>
    <message>
        <source>The skill the demonstration shows; Preview then checks its effect</source>
        <translation>Gösterimin gösterdiği beceri; Önizle onun etkisini denetler</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>Ye&amp;ni</translation>
    </message>
    <message>
        <source>Start a new demonstration</source>
        <translation>Yeni bir gösterime başla</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Etiket:</translation>
    </message>
    <message>
        <source>Gripper target</source>
        <translation>Tutucu hedefi</translation>
    </message>
    <message>
        <source>Click here, then move the gripper with the keys</source>
        <translation>Buraya tıklayın, sonra tutucuyu tuşlarla hareket ettirin</translation>
    </message>
    <message>
        <source>Arrows: x, y · Page Up/Down: z · R/F, T/G, Y/H: roll, pitch, yaw · Space: open or close · Enter: add key · Delete: delete key. Steps of 1 cm or 5°, with Shift 1 mm or 1°. Or drag the handles on the gripper in the 3D view.</source>
        <translation>Oklar: x, y · Page Up/Down: z · R/F, T/G, Y/H: yuvarlanma, yunuslama, sapma · Boşluk: aç veya kapat · Enter: anahtar kare ekle · Delete: anahtar kareyi sil. Adımlar 1 cm veya 5°, Shift ile 1 mm veya 1°. Ya da 3B görünümde tutucunun tutamaçlarını sürükleyin.</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Anahtar kareler</translation>
    </message>
    <message>
        <source>&amp;Add key</source>
        <translation>Anahtar kare &amp;ekle</translation>
    </message>
    <message>
        <source>A key at the target (Enter)</source>
        <translation>Hedefte bir anahtar kare (Enter)</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Sil</translation>
    </message>
    <message>
        <source>Delete the chosen key</source>
        <translation>Seçili anahtar kareyi sil</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Yukarı</translation>
    </message>
    <message>
        <source>Swap the chosen key with the one before</source>
        <translation>Seçili anahtar kareyi öncekiyle değiştir</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Aşağı</translation>
    </message>
    <message>
        <source>Swap the chosen key with the next</source>
        <translation>Seçili anahtar kareyi sonrakiyle değiştir</translation>
    </message>
    <message>
        <source>Pre&amp;view</source>
        <translation>Ön&amp;izle</translation>
    </message>
    <message>
        <source>Play the motion in the kitchen simulator, its events on the timeline</source>
        <translation>Hareketi mutfak benzetiminde oynat, olayları zaman çizelgesinde</translation>
    </message>
    <message>
        <source>&amp;Save as demonstration</source>
        <translation>Gösterim olarak &amp;kaydet</translation>
    </message>
    <message>
        <source>Add it and its kitchen to the data folder</source>
        <translation>Onu ve mutfağını veri klasörüne ekle</translation>
    </message>
    <message>
        <source>&amp;Make variations</source>
        <translation>&amp;Varyasyon üret</translation>
    </message>
    <message>
        <source>Move the objects the keys follow, run each in the simulator and add those that still have the effect</source>
        <translation>Anahtar karelerin izlediği nesneleri taşı, her birini benzetimde çalıştır ve etkisini hâlâ gösterenleri ekle</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>İptal</translation>
    </message>
    <message>
        <source>Stop making variations</source>
        <translation>Varyasyon üretmeyi durdur</translation>
    </message>
    <message>
        <source>the gripper</source>
        <translation>tutucu</translation>
    </message>
    <message>
        <source>(no label)</source>
        <translation>(etiket yok)</translation>
    </message>
    <message>
        <source>The arm follows the target.</source>
        <translation>Kol hedefi izliyor.</translation>
    </message>
    <message>
        <source>The arm cannot follow: %1. It stays at the last pose it reached.</source>
        <translation>Kol izleyemiyor: %1. Ulaştığı son duruşta kalıyor.</translation>
    </message>
    <message>
        <source>From &amp;demo</source>
        <translation>Gösterim&amp;den</translation>
    </message>
    <message>
        <source>Keys from the demonstration selected in the Demonstrations dock, in its own kitchen, to edit it or make variations of it</source>
        <translation>Gösterimler panelinde seçili gösterimin anahtar kareleri, kendi mutfağında: onu düzenlemek ya da varyasyonlarını üretmek için</translation>
    </message>
</context>
<context>
    <name>sb::AuthoringController</name>
    <message>
        <source>x %1  y %2  z %3 m · gripper %4</source>
        <translation>x %1  y %2  z %3 m · tutucu %4</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>kapalı</translation>
    </message>
    <message>
        <source>open</source>
        <translation>açık</translation>
    </message>
    <message>
        <source>Click the target box, then move the gripper with the keys or drag its handles in the 3D view; Enter adds a key.</source>
        <translation>Hedef kutusuna tıklayın, sonra tutucuyu tuşlarla hareket ettirin ya da 3B görünümde tutamaçlarını sürükleyin; Enter bir anahtar kare ekler.</translation>
    </message>
    <message>
        <source>Authoring draws the gripper only: %1</source>
        <translation>Gösterim hazırlama yalnızca tutucuyu çizer: %1</translation>
    </message>
    <message>
        <source>A new demonstration in %1.</source>
        <translation>%1 içinde yeni bir gösterim.</translation>
    </message>
    <message>
        <source>Unsaved demonstration</source>
        <translation>Kaydedilmemiş gösterim</translation>
    </message>
    <message numerus="yes">
        <source>The demonstration being authored (%n key(s)) is not saved. Discard it?</source>
        <translation>
            <numerusform>Hazırlanan gösterim (%n anahtar kare) kaydedilmedi. Atılsın mı?</numerusform>
        </translation>
    </message>
    <message>
        <source>Move the gripper</source>
        <translation>Tutucuyu taşı</translation>
    </message>
    <message>
        <source>Turn the gripper</source>
        <translation>Tutucuyu döndür</translation>
    </message>
    <message>
        <source>Close the gripper</source>
        <translation>Tutucuyu kapat</translation>
    </message>
    <message>
        <source>Open the gripper</source>
        <translation>Tutucuyu aç</translation>
    </message>
    <message>
        <source>No key added: the arm cannot reach the target (%1).</source>
        <translation>Anahtar kare eklenmedi: kol hedefe ulaşamıyor (%1).</translation>
    </message>
    <message>
        <source>Add key %1</source>
        <translation>%1. anahtar kareyi ekle</translation>
    </message>
    <message>
        <source>Key %1 at %2 s%3.</source>
        <translation>%1. anahtar kare %2 s&apos;de%3.</translation>
    </message>
    <message>
        <source>, relative to %1</source>
        <translation>, %1 nesnesine göre</translation>
    </message>
    <message>
        <source>Delete key %1</source>
        <translation>%1. anahtar kareyi sil</translation>
    </message>
    <message>
        <source>Move key %1</source>
        <translation>%1. anahtar kareyi taşı</translation>
    </message>
    <message>
        <source>Key %1 must come after key %2 (%3 s) and before the next.</source>
        <translation>%1. anahtar kare %2. anahtar kareden (%3 s) sonra ve bir sonrakinden önce gelmeli.</translation>
    </message>
    <message>
        <source>Set the time of key %1</source>
        <translation>%1. anahtar karenin zamanını ayarla</translation>
    </message>
    <message>
        <source>Set the gripper of key %1</source>
        <translation>%1. anahtar karenin tutucusunu ayarla</translation>
    </message>
    <message>
        <source>Label the demonstration</source>
        <translation>Gösterimi etiketle</translation>
    </message>
    <message>
        <source>Hold %1</source>
        <translation>%1 nesnesini tut</translation>
    </message>
    <message>
        <source>Place %1 in %2</source>
        <translation>%1 nesnesini %2 bölgesine yerleştir</translation>
    </message>
    <message>
        <source>Drag the gripper</source>
        <translation>Tutucuyu sürükle</translation>
    </message>
    <message>
        <source>%1 needs two keys or more.</source>
        <translation>%1 için iki veya daha çok anahtar kare gerekir.</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Önizleme</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%2 s&apos;de %1</translation>
    </message>
    <message>
        <source>no events</source>
        <translation>olay yok</translation>
    </message>
    <message>
        <source>Preview: it works (%1).</source>
        <translation>Önizleme: çalışıyor (%1).</translation>
    </message>
    <message>
        <source>Preview: it fails at %1 (%2).</source>
        <translation>Önizleme: %1 noktasında başarısız (%2).</translation>
    </message>
    <message>
        <source>Save demonstrations in</source>
        <translation>Gösterimleri şuraya kaydet</translation>
    </message>
    <message>
        <source>%1 not saved: %2</source>
        <translation>%1 kaydedilmedi: %2</translation>
    </message>
    <message>
        <source>%1: %2 added to %3</source>
        <translation>%1: %2, %3 klasörüne eklendi</translation>
    </message>
    <message>
        <source>Saving</source>
        <translation>Kaydetme</translation>
    </message>
    <message>
        <source>Not saved: the demonstration fails at %1.</source>
        <translation>Kaydedilmedi: gösterim %1 noktasında başarısız.</translation>
    </message>
    <message>
        <source>Demonstration</source>
        <translation>Gösterim</translation>
    </message>
    <message>
        <source>Saved as a demonstration.</source>
        <translation>Gösterim olarak kaydedildi.</translation>
    </message>
    <message>
        <source>Variations</source>
        <translation>Varyasyonlar</translation>
    </message>
    <message numerus="yes">
        <source>Making %n variation(s) …</source>
        <translation>
            <numerusform>%n varyasyon üretiliyor …</numerusform>
        </translation>
    </message>
    <message>
        <source>Variations: %1 of %2 kept after %3 tries …</source>
        <translation>Varyasyonlar: %3 denemeden sonra %2 içinden %1 tutuldu …</translation>
    </message>
    <message>
        <source>No variations: %1</source>
        <translation>Varyasyon yok: %1</translation>
    </message>
    <message>
        <source>No variation kept: %1.</source>
        <translation>Hiçbir varyasyon tutulmadı: %1.</translation>
    </message>
    <message>
        <source>Variations: %1.</source>
        <translation>Varyasyonlar: %1.</translation>
    </message>
    <message>
        <source>New demonstration</source>
        <translation>Yeni gösterim</translation>
    </message>
    <message>
        <source>Select a demonstration in the Demonstrations dock first.</source>
        <translation>Önce Gösterimler panelinde bir gösterim seçin.</translation>
    </message>
    <message>
        <source>No keys from %1: %2</source>
        <translation>%1 gösteriminden anahtar kare yok: %2</translation>
    </message>
    <message>
        <source>Keys from %1</source>
        <translation>%1 gösteriminden anahtar kareler</translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) from %1; Preview plays them, Make variations varies them.</source>
        <translation>
            <numerusform>%1 gösteriminden %n anahtar kare; Önizle onları oynatır, Varyasyon üret onları çeşitlendirir.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::BusyIndicator</name>
    <message>
        <source>Cancel</source>
        <translation>İptal</translation>
    </message>
    <message>
        <source>Stop after the file being read; the data shown stays</source>
        <translation>Okunan dosyadan sonra dur; gösterilen veri kalır</translation>
    </message>
    <message>
        <source>%v of %m files</source>
        <translation>%v / %m dosya</translation>
    </message>
</context>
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
    <message>
        <source>Wheel: zoom the time around the mouse. Ctrl+wheel: zoom the values.
Drag: pan. Double-click: the whole plot. Hover a line to read its values.</source>
        <translation>Tekerlek: zamanı farenin olduğu yerde yakınlaştırır. Ctrl+tekerlek: değerleri yakınlaştırır.
Sürükleme: kaydırır. Çift tıklama: grafiğin tamamı. Değerlerini okumak için fareyi bir çizginin üzerine getirin.</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>Yakınlaştırmayı sıfırla</translation>
    </message>
    <message>
        <source>Show the whole plot again (double-clicking the plot does too)</source>
        <translation>Grafiğin tamamını yeniden göster (grafiğe çift tıklamak da aynısını yapar)</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 sn</translation>
    </message>
    <message>
        <source>t = %1 (normalized)</source>
        <translation>t = %1 (normalize edilmiş)</translation>
    </message>
</context>
<context>
    <name>sb::ChannelsDialog</name>
    <message>
        <source>Channels</source>
        <translation>Kanallar</translation>
    </message>
    <message>
        <source>Which columns of your logs are the gripper&apos;s pose. Detected from the names and values; correct what is wrong and apply to import again.</source>
        <translation>Kayıtlarınızdaki hangi sütunların kıskacın pozu olduğu. Adlardan ve değerlerden algılandı; yanlış olanı düzeltin ve yeniden içe aktarmak için uygulayın.</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Konum</translation>
    </message>
    <message>
        <source>Orientation</source>
        <translation>Yönelim</translation>
    </message>
    <message>
        <source>Gripper</source>
        <translation>Kıskaç</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>birim</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zaman</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Çerçeve</translation>
    </message>
    <message>
        <source>Apply and import again</source>
        <translation>Uygula ve yeniden içe aktar</translation>
    </message>
    <message>
        <source>open</source>
        <translation>açık</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>kapalı</translation>
    </message>
    <message>
        <source>The data frame&apos;s origin in the robot base frame (m)</source>
        <translation>Veri çerçevesinin robot taban çerçevesindeki orijini (m)</translation>
    </message>
    <message>
        <source>The data frame&apos;s rotation as a unit quaternion</source>
        <translation>Veri çerçevesinin birim kuaterniyon olarak dönüşü</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(yok)</translation>
    </message>
    <message>
        <source>The frame&apos;s rotation is not a unit quaternion (norm %1).</source>
        <translation>Çerçevenin dönüşü birim kuaterniyon değil (norm %1).</translation>
    </message>
    <message>
        <source>The gripper&apos;s open and closed values must differ.</source>
        <translation>Kıskacın açık ve kapalı değerleri farklı olmalı.</translation>
    </message>
</context>
<context>
    <name>sb::DataController</name>
    <message>
        <source>An import is already running; wait for it to finish.</source>
        <translation>Zaten bir içe aktarma sürüyor; bitmesini bekleyin.</translation>
    </message>
    <message>
        <source>A discovery is running; cancel it before loading other data.</source>
        <translation>Bir keşif çalışıyor; başka veri yüklemeden önce iptal edin.</translation>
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
        <source>No position is mapped, so %1 cannot be shown on the robot.</source>
        <translation>Konum eşlenmedi, bu yüzden %1 robotta gösterilemez.</translation>
    </message>
    <message>
        <source>Preview: %1 of %2 samples of %3 lie outside the robot&apos;s workspace (the first at %4 s). Check the position unit and the frame.</source>
        <translation>Önizleme: %3 gösteriminin %2 örneğinden %1 tanesi robotun çalışma alanının dışında (ilki %4 s&apos;de). Konum birimini ve çerçeveyi kontrol edin.</translation>
    </message>
    <message>
        <source>Preview: %1 on the robot in the 3D view; it reaches all %2 samples.</source>
        <translation>Önizleme: %1 3B görünümde robotta; %2 örneğin hepsine ulaşıyor.</translation>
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
        <source>&amp;Channels (pose map)…</source>
        <translation>&amp;Kanallar (poz haritası)…</translation>
    </message>
    <message>
        <source>The import of %1 was cancelled; the data shown did not change.</source>
        <translation>%1 içe aktarımı iptal edildi; gösterilen veri değişmedi.</translation>
    </message>
    <message>
        <source>Import cancelled.</source>
        <translation>İçe aktarım iptal edildi.</translation>
    </message>
    <message>
        <source>Preview: %1 on the robot in the 3D view. At %2 of %3 samples (the first at %4 s) the arm would have to go through the furniture (%5); they are drawn in red.</source>
        <translation>Önizleme: %1 3B görünümde robotta. %3 örneğin %2 tanesinde (ilki %4 s&apos;de) kol mobilyanın içinden geçmek zorunda kalırdı (%5); bu kareler kırmızı çizilir.</translation>
    </message>
    <message>
        <source>Preview: the robot cannot follow %1 of %2 samples of %3 (the first at %4 s: %5). Check the position unit and the frame.</source>
        <translation>Önizleme: robot %3 verisinin %2 örneğinden %1 tanesini izleyemiyor (ilki %4 s&apos;de: %5). Konum birimini ve çerçeveyi denetleyin.</translation>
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
    <name>sb::KeyTableModel</name>
    <message>
        <source>closed</source>
        <translation>kapalı</translation>
    </message>
    <message>
        <source>open</source>
        <translation>açık</translation>
    </message>
    <message>
        <source>kitchen</source>
        <translation>mutfak</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zaman (s)</translation>
    </message>
    <message>
        <source>Gripper</source>
        <translation>Tutucu</translation>
    </message>
    <message>
        <source>Position (m)</source>
        <translation>Konum (m)</translation>
    </message>
    <message>
        <source>Relative to</source>
        <translation>Göre</translation>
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
    <name>sb::LabelingController</name>
    <message>
        <source>&amp;Label with</source>
        <translation>Şu&amp;nunla etiketle</translation>
    </message>
    <message>
        <source>&amp;Cancel labeling</source>
        <translation>Etiketlemeyi &amp;iptal et</translation>
    </message>
    <message>
        <source>skill %1</source>
        <translation>beceri %1</translation>
    </message>
    <message>
        <source>the selected skill</source>
        <translation>seçili beceri</translation>
    </message>
    <message>
        <source>%1 with the &amp;offline labeler</source>
        <translation>%1, &amp;çevrimdışı etiketleyiciyle</translation>
    </message>
    <message>
        <source>&amp;All skills with the offline labeler</source>
        <translation>&amp;Tüm beceriler, çevrimdışı etiketleyiciyle</translation>
    </message>
    <message>
        <source>a VLM (none set in Tools › Settings)</source>
        <translation>bir görsel-dil modeli (Araçlar › Ayarlar&apos;da ayarlanmamış)</translation>
    </message>
    <message>
        <source>%1 with %2</source>
        <translation>%1, %2 ile</translation>
    </message>
    <message>
        <source>All skills with %1</source>
        <translation>Tüm beceriler, %1 ile</translation>
    </message>
    <message>
        <source>Labeling is running; cancel it or wait.</source>
        <translation>Etiketleme çalışıyor; iptal edin ya da bekleyin.</translation>
    </message>
    <message>
        <source>No skills to label: run a discovery first.</source>
        <translation>Etiketlenecek beceri yok: önce bir keşif çalıştırın.</translation>
    </message>
    <message>
        <source>Select a skill to label.</source>
        <translation>Etiketlemek için bir beceri seçin.</translation>
    </message>
    <message>
        <source>The VLM settings are not usable: %1</source>
        <translation>Görsel-dil modeli ayarları kullanılamıyor: %1</translation>
    </message>
    <message>
        <source>Skill %1 is not labeled: %2</source>
        <translation>Beceri %1 etiketlenmedi: %2</translation>
    </message>
    <message>
        <source>None of the skills can be labeled; see the Log.</source>
        <translation>Becerilerin hiçbiri etiketlenemiyor; Günlüğe bakın.</translation>
    </message>
    <message>
        <source>the offline labeler</source>
        <translation>çevrimdışı etiketleyici</translation>
    </message>
    <message numerus="yes">
        <source>Labeling %n skill(s) with %1 …</source>
        <translation>
            <numerusform>%n beceri %1 ile etiketleniyor …</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Labeling failed after %n proposal(s): %1</source>
        <translation>
            <numerusform>Etiketleme %n öneriden sonra başarısız oldu: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Labeling cancelled: %1 of %2 skill(s) labeled.</source>
        <translation>Etiketleme iptal edildi: %2 beceriden %1 tanesi etiketlendi.</translation>
    </message>
    <message>
        <source>Labeling stopped: the skills changed.</source>
        <translation>Etiketleme durduruldu: beceriler değişti.</translation>
    </message>
    <message>
        <source>Skill %1 is not among the discovered skills.</source>
        <translation>Beceri %1 keşfedilen beceriler arasında değil.</translation>
    </message>
    <message>
        <source>No proposal has a confidence of %1 or more.</source>
        <translation>Hiçbir önerinin güveni %1 veya daha fazla değil.</translation>
    </message>
    <message numerus="yes">
        <source>accept %n proposal(s) at or above %1</source>
        <translation>
            <numerusform>%1 ve üstündeki %n öneriyi kabul et</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s) made.</source>
        <translation>
            <numerusform>%n öneri yapıldı.</numerusform>
        </translation>
    </message>
    <message>
        <source>No proposal is waiting.</source>
        <translation>Bekleyen öneri yok.</translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s) waiting: accept or reject them.</source>
        <translation>
            <numerusform>%n öneri bekliyor: kabul edin veya reddedin.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::LabelingPanel</name>
    <message>
        <source>&amp;Accept</source>
        <translation>&amp;Kabul et</translation>
    </message>
    <message>
        <source>&amp;Reject</source>
        <translation>&amp;Reddet</translation>
    </message>
    <message>
        <source>Accept all &amp;at or above</source>
        <translation>Tümünü kabul et, güveni en &amp;az</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>İptal</translation>
    </message>
    <message>
        <source>Make the selected proposal the skill&apos;s label (Ctrl+Z undoes it)</source>
        <translation>Seçili öneriyi becerinin etiketi yap (Ctrl+Z geri alır)</translation>
    </message>
    <message>
        <source>Drop the selected proposal (Ctrl+Z brings it back)</source>
        <translation>Seçili öneriyi at (Ctrl+Z geri getirir)</translation>
    </message>
    <message>
        <source>Accept, for every skill, its most confident proposal at or above this confidence; proposals that name no schema label are left</source>
        <translation>Her beceri için bu güven değerinde veya üstündeki en yüksek güvenli önerisini kabul et; hiçbir şema etiketi belirtmeyen öneriler olduğu gibi bırakılır</translation>
    </message>
    <message>
        <source>No labeling run yet: use Label with… in the Skills dock.</source>
        <translation>Henüz etiketleme çalıştırılmadı: Beceriler panelindeki Şununla etiketle… düğmesini kullanın.</translation>
    </message>
    <message>
        <source>Cancelling after the current request…</source>
        <translation>Geçerli istekten sonra iptal ediliyor…</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Etiket:</translation>
    </message>
    <message>
        <source>Confidence:</source>
        <translation>Güven:</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Kaynak:</translation>
    </message>
    <message>
        <source>Proposed:</source>
        <translation>Önerilme zamanı:</translation>
    </message>
    <message>
        <source>Analysis / reason:</source>
        <translation>Analiz / gerekçe:</translation>
    </message>
    <message>
        <source>Select a proposal to see its snapshot grid.</source>
        <translation>Anlık görüntü ızgarasını görmek için bir öneri seçin.</translation>
    </message>
    <message>
        <source>No proposals.</source>
        <translation>Öneri yok.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; (skill %2)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (beceri %2)</translation>
    </message>
    <message>
        <source>&lt;i&gt;The answer names no schema label; it is applied to nothing.&lt;/i&gt; (skill %1)</source>
        <translation>&lt;i&gt;Yanıt hiçbir şema etiketi belirtmiyor; hiçbir şeye uygulanmaz.&lt;/i&gt; (beceri %1)</translation>
    </message>
    <message>
        <source>%1 (no model)</source>
        <translation>%1 (model yok)</translation>
    </message>
    <message>
        <source>%1, model %2</source>
        <translation>%1, model %2</translation>
    </message>
    <message>
        <source>Whole answer:
</source>
        <translation>Yanıtın tamamı:
</translation>
    </message>
    <message>
        <source>Rendering the snapshot grid of skill %1…</source>
        <translation>%1 becerisinin anlık görüntü ızgarası oluşturuluyor…</translation>
    </message>
    <message>
        <source>Skill %1: %2 × %3 cells in execution order; click to enlarge</source>
        <translation>Beceri %1: yürütme sırasına göre %2 × %3 hücre; büyütmek için tıklayın</translation>
    </message>
    <message>
        <source>Snapshot grid of skill %1</source>
        <translation>%1 becerisinin anlık görüntü ızgarası</translation>
    </message>
    <message>
        <source>Labeling skill %1 of %2 (skill %3)</source>
        <translation>Beceri etiketleniyor: %1 / %2 (beceri %3)</translation>
    </message>
    <message>
        <source> · about %1 left</source>
        <translation> · yaklaşık %1 kaldı</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 sn</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 dk</translation>
    </message>
    <message>
        <source>The snapshot grid of skill %1 could not be rendered: %2</source>
        <translation>%1 becerisinin anlık görüntü ızgarası çizilemedi: %2</translation>
    </message>
</context>
<context>
    <name>sb::LabelingTask</name>
    <message>
        <source>skill %1: %2</source>
        <translation>beceri %1: %2</translation>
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
        <source>&amp;Recent</source>
        <translation>&amp;Son kullanılanlar</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Çıkış</translation>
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
        <source>Skills</source>
        <translation>Beceriler</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>Eğitim</translation>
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
        <source>Labeling</source>
        <translation>Etiketleme</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>Düzeni &amp;sıfırla</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Klavye kısayolları</translation>
    </message>
    <message>
        <source>Author</source>
        <translation>Hazırla</translation>
    </message>
</context>
<context>
    <name>sb::PlanPanel</name>
    <message>
        <source>Type a goal or pick a task, then press Plan.</source>
        <translation>Bir hedef yazın ya da bir görev seçin, ardından Planla&apos;ya basın.</translation>
    </message>
    <message>
        <source>kitchen </source>
        <translation>mutfak </translation>
    </message>
    <message>
        <source>Each task comes with ten initial kitchens</source>
        <translation>Her görev on başlangıç mutfağıyla gelir</translation>
    </message>
    <message>
        <source>Task:</source>
        <translation>Görev:</translation>
    </message>
    <message>
        <source>e.g. in(tomato, pot) and every sour at left of stove</source>
        <translation>ör. in(tomato, pot) and every sour at left of stove</translation>
    </message>
    <message>
        <source>Goal:</source>
        <translation>Hedef:</translation>
    </message>
    <message>
        <source>&amp;Symbolic</source>
        <translation>&amp;Sembolik</translation>
    </message>
    <message>
        <source>&amp;LLM</source>
        <translation>&amp;LLM</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planla</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>Çalış&amp;tır</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>İptal</translation>
    </message>
    <message>
        <source>Planner:</source>
        <translation>Planlayıcı:</translation>
    </message>
    <message>
        <source>Double-click an action, object or location to change it; drag a row to reorder</source>
        <translation>Değiştirmek için bir eyleme, nesneye ya da konuma çift tıklayın; yeniden sıralamak için bir satırı sürükleyin</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Ekle</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>&amp;Kaldır</translation>
    </message>
    <message>
        <source>&amp;Up</source>
        <translation>&amp;Yukarı</translation>
    </message>
    <message>
        <source>&amp;Down</source>
        <translation>&amp;Aşağı</translation>
    </message>
    <message>
        <source>No task suite for this kitchen: %1</source>
        <translation>Bu mutfak için görev takımı yok: %1</translation>
    </message>
    <message>
        <source>(typed goal in the project&apos;s kitchen)</source>
        <translation>(projenin mutfağında yazılan hedef)</translation>
    </message>
    <message>
        <source>Ask %1 for the plan, then check it against the kitchen</source>
        <translation>Planı %1 modelinden iste, ardından mutfağa göre denetle</translation>
    </message>
    <message>
        <source>Configure a language model in Tools &gt; Settings first</source>
        <translation>Önce Araçlar &gt; Ayarlar&apos;da bir dil modeli yapılandırın</translation>
    </message>
    <message>
        <source>Type a goal first.</source>
        <translation>Önce bir hedef yazın.</translation>
    </message>
    <message>
        <source>Fix the goal first.</source>
        <translation>Önce hedefi düzeltin.</translation>
    </message>
    <message>
        <source>Asking %1 …</source>
        <translation>%1 modeline soruluyor …</translation>
    </message>
    <message>
        <source>Planning failed: %1</source>
        <translation>Planlama başarısız: %1</translation>
    </message>
    <message>
        <source>Planning cancelled.</source>
        <translation>Planlama iptal edildi.</translation>
    </message>
    <message>
        <source>Plan %1</source>
        <translation>Plan: %1</translation>
    </message>
    <message>
        <source>No valid plan: %1</source>
        <translation>Geçerli plan yok: %1</translation>
    </message>
    <message>
        <source>Busy</source>
        <translation>Meşgul</translation>
    </message>
    <message>
        <source>Plan first: there are no steps to run</source>
        <translation>Önce planlayın: çalıştırılacak adım yok</translation>
    </message>
    <message>
        <source>Fix step %1 first</source>
        <translation>Önce %1. adımı düzeltin</translation>
    </message>
    <message>
        <source>Train the skills first: there is no skill model</source>
        <translation>Önce becerileri eğitin: beceri modeli yok</translation>
    </message>
    <message>
        <source>Label the skills first: no skill has a label yet</source>
        <translation>Önce becerileri etiketleyin: henüz hiçbir becerinin etiketi yok</translation>
    </message>
    <message>
        <source>Execute the steps with the labeled skills</source>
        <translation>Adımları etiketli becerilerle yürüt</translation>
    </message>
    <message>
        <source>Find the steps that reach the goal</source>
        <translation>Hedefe ulaşan adımları bul</translation>
    </message>
    <message>
        <source>Type a goal the parser accepts first</source>
        <translation>Önce ayrıştırıcının kabul ettiği bir hedef yazın</translation>
    </message>
    <message>
        <source>Running step %1 of %2 …</source>
        <translation>Adım %1 / %2 çalıştırılıyor …</translation>
    </message>
    <message>
        <source>about %1 s left</source>
        <translation>yaklaşık %1 sn kaldı</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>Çalıştırma başarısız: %1</translation>
    </message>
    <message>
        <source>Run cancelled before step %1.</source>
        <translation>Çalıştırma %1. adımdan önce iptal edildi.</translation>
    </message>
    <message>
        <source>✓ Done: every step ran and the goal holds.</source>
        <translation>✓ Bitti: her adım çalıştı ve hedef sağlanıyor.</translation>
    </message>
    <message>
        <source>✗ %1</source>
        <translation>✗ %1</translation>
    </message>
    <message>
        <source>Stopping …</source>
        <translation>Durduruluyor …</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>Plan:</translation>
    </message>
    <message>
        <source>The plans saved in the project; each keeps its last run</source>
        <translation>Projede kayıtlı planlar; her biri son çalıştırmasını saklar</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>Ye&amp;ni</translation>
    </message>
    <message>
        <source>Start another plan; the shown one stays in the list</source>
        <translation>Yeni bir plan başlat; gösterilen plan listede kalır</translation>
    </message>
    <message>
        <source>Dele&amp;te</source>
        <translation>S&amp;il</translation>
    </message>
    <message>
        <source>Remove the shown plan from the project</source>
        <translation>Gösterilen planı projeden kaldır</translation>
    </message>
    <message>
        <source>(new plan)</source>
        <translation>(yeni plan)</translation>
    </message>
    <message>
        <source>(no goal)</source>
        <translation>(hedef yok)</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>A plan could not be shown: %1</source>
        <translation>Bir plan gösterilemedi: %1</translation>
    </message>
    <message>
        <source>Searching for a plan with the fewest side effects …</source>
        <translation>En az yan etkili plan aranıyor …</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) planned; the plan also changes what the goal did not ask for: %1. Press Run to execute them.</source>
        <translation>
            <numerusform>%n adım planlandı; plan hedefin istemediği şeyleri de değiştiriyor: %1. Çalıştırmak için Çalıştır&apos;a basın.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) planned, with no side effects. Press Run to execute them.</source>
        <translation>
            <numerusform>%n adım planlandı, yan etkisiz. Çalıştırmak için Çalıştır&apos;a basın.</numerusform>
        </translation>
    </message>
    <message>
        <source>side effect: %1</source>
        <translation>yan etki: %1</translation>
    </message>
    <message>
        <source>Search over the kitchen&apos;s symbolic state: the plan that changes least beyond the goal, then the shortest</source>
        <translation>Mutfağın sembolik durumunda arama: hedefin ötesinde en az şeyi değiştiren, sonra en kısa plan</translation>
    </message>
    <message>
        <source>Type a goal or choose a task, then Plan.</source>
        <translation>Bir hedef yazın veya bir görev seçin, sonra Planla&apos;ya basın.</translation>
    </message>
    <message>
        <source>Press Plan to find the steps.</source>
        <translation>Adımları bulmak için Planla&apos;ya basın.</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s), not run yet. Press Run to execute them.</source>
        <translation>
            <numerusform>%n adım, henüz çalıştırılmadı. Çalıştırmak için Çalıştır&apos;a basın.</numerusform>
        </translation>
    </message>
    <message>
        <source>Column %1: </source>
        <translation>Sütun %1: </translation>
    </message>
    <message>
        <source>Line %1, column %2: </source>
        <translation>Satır %1, sütun %2: </translation>
    </message>
    <message>
        <source>Enter: plan · Shift+Enter: new line · words complete as you type</source>
        <translation>Enter: planla · Shift+Enter: yeni satır · sözcükler yazarken tamamlanır</translation>
    </message>
    <message>
        <source>Rena&amp;me…</source>
        <translation>Yeniden a&amp;dlandır…</translation>
    </message>
    <message>
        <source>Give the shown plan a name of your own</source>
        <translation>Gösterilen plana kendi adınızı verin</translation>
    </message>
    <message>
        <source>Rename plan</source>
        <translation>Planı yeniden adlandır</translation>
    </message>
    <message>
        <source>Name (empty: named after its task or goal):</source>
        <translation>Ad (boş: görevinin veya hedefinin adını alır):</translation>
    </message>
</context>
<context>
    <name>sb::PlanStepModel</name>
    <message>
        <source>Add step %1</source>
        <translation>%1. adımı ekle</translation>
    </message>
    <message>
        <source>Remove step %1</source>
        <translation>%1. adımı kaldır</translation>
    </message>
    <message>
        <source>Move step %1 to %2</source>
        <translation>%1. adımı %2. sıraya taşı</translation>
    </message>
    <message>
        <source>Step %1, %2: %3</source>
        <translation>Adım %1, %2: %3</translation>
    </message>
    <message>
        <source>✓ done</source>
        <translation>✓ bitti</translation>
    </message>
    <message>
        <source>✗ %1</source>
        <translation>✗ %1</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Eylem</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Nesne</translation>
    </message>
    <message>
        <source>Location</source>
        <translation>Konum</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Sonuç</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Artık</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Yinelemeler</translation>
    </message>
    <message>
        <source>Change step %1 to %2</source>
        <translation>%1. adımı %2 olarak değiştir</translation>
    </message>
    <message>
        <source>✓ done (candidate plan %1)</source>
        <translation>✓ bitti (aday plan %1)</translation>
    </message>
</context>
<context>
    <name>sb::PlanningController</name>
    <message>
        <source>Plans cannot run: %1</source>
        <translation>Planlar çalıştırılamıyor: %1</translation>
    </message>
    <message>
        <source>The saved plans were not restored: %1</source>
        <translation>Kayıtlı planlar geri yüklenemedi: %1</translation>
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
    <name>sb::ProjectSession</name>
    <message>
        <source>skillbench projects (*.%1);;All files (*)</source>
        <translation>skillbench projeleri (*.%1);;Tüm dosyalar (*)</translation>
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
        <source>Saved project %1.</source>
        <translation>Proje kaydedildi: %1.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 kaydedildi</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Projeyi farklı kaydet</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Proje aç</translation>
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
        <source>%1 no longer exists; removed from the recent list.</source>
        <translation>%1 artık yok; son kullanılanlar listesinden çıkarıldı.</translation>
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
        <source>New from built-in &amp;kitchen</source>
        <translation>Yerleşik &amp;mutfaktan yeni</translation>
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
        <source>Several items were dropped; only %1 is imported.</source>
        <translation>Birden çok öğe bırakıldı; yalnızca %1 içe aktarılıyor.</translation>
    </message>
    <message numerus="yes">
        <source>%n skill(s)</source>
        <translation>
            <numerusform>%n beceri</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n etiket</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s)</source>
        <translation>
            <numerusform>%n öneri</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n plan(s)</source>
        <translation>
            <numerusform>%n plan</numerusform>
        </translation>
    </message>
    <message>
        <source>Open data</source>
        <translation>Veri aç</translation>
    </message>
    <message>
        <source>This project already holds the data of %1.</source>
        <translation>Bu proje zaten %1 verisini içeriyor.</translation>
    </message>
    <message>
        <source>Open %1 in a new project, or replace this project&apos;s data? Replacing drops what was found in the old data: %2.</source>
        <translation>%1 yeni bir projede mi açılsın, yoksa bu projenin verisi mi değiştirilsin? Değiştirmek eski veride bulunanları siler: %2.</translation>
    </message>
    <message>
        <source>Open in &amp;New Project</source>
        <translation>&amp;Yeni projede aç</translation>
    </message>
    <message>
        <source>&amp;Replace Data</source>
        <translation>Veriyi &amp;değiştir</translation>
    </message>
    <message>
        <source>Not saved: the changes are only in this window</source>
        <translation>Kaydedilmedi: değişiklikler yalnızca bu pencerede</translation>
    </message>
    <message>
        <source>The project could not be saved:
%1

Your changes are kept in this window. Save them somewhere else?</source>
        <translation>Proje kaydedilemedi:
%1

Değişiklikleriniz bu pencerede duruyor. Başka bir yere kaydedilsin mi?</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>&amp;Farklı kaydet…</translation>
    </message>
</context>
<context>
    <name>sb::ProposalTableModel</name>
    <message>
        <source>reject the proposal %1 for skill %2</source>
        <translation>%2 becerisi için %1 önerisini reddet</translation>
    </message>
    <message>
        <source>accept %1 for skill %2</source>
        <translation>%2 becerisi için %1 önerisini kabul et</translation>
    </message>
    <message>
        <source>no schema label: %1</source>
        <translation>şema etiketi yok: %1</translation>
    </message>
    <message>
        <source>Proposed by %1 on %2</source>
        <translation>Öneren: %1, %2</translation>
    </message>
    <message>
        <source>Skill</source>
        <translation>Beceri</translation>
    </message>
    <message>
        <source>Proposed label</source>
        <translation>Önerilen etiket</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>Güven</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Kaynak</translation>
    </message>
</context>
<context>
    <name>sb::RecentMenu</name>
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
    <name>sb::RobotViewController</name>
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
        <source>&amp;Load robot (URDF)…</source>
        <translation>&amp;Robot yükle (URDF)…</translation>
    </message>
    <message>
        <source>Use bundled &amp;UR10</source>
        <translation>Yerleşik &amp;UR10 kullan</translation>
    </message>
    <message>
        <source>Camera: %1 (%2)</source>
        <translation>Kamera: %1 (%2)</translation>
    </message>
</context>
<context>
    <name>sb::RobotViewPanel</name>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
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
    <message>
        <source>&amp;General</source>
        <translation>&amp;Genel</translation>
    </message>
    <message>
        <source>&amp;Vision-language model</source>
        <translation>Gö&amp;rsel-dil modeli</translation>
    </message>
    <message>
        <source>Offline labeler (no network)</source>
        <translation>Çevrimdışı etiketleyici (ağ yok)</translation>
    </message>
    <message>
        <source>OpenAI-compatible (OpenAI, Ollama, llama.cpp, vLLM)</source>
        <translation>OpenAI uyumlu (OpenAI, Ollama, llama.cpp, vLLM)</translation>
    </message>
    <message>
        <source>Google Gemini</source>
        <translation>Google Gemini</translation>
    </message>
    <message>
        <source>&amp;Remember the key (stored unencrypted in the settings)</source>
        <translation>Anahtarı &amp;hatırla (ayarlarda şifrelenmeden saklanır)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> sn</translation>
    </message>
    <message>
        <source>Per request; a skill takes two requests</source>
        <translation>İstek başına; bir beceri iki istek gerektirir</translation>
    </message>
    <message>
        <source>rows ×</source>
        <translation>satır ×</translation>
    </message>
    <message>
        <source>columns</source>
        <translation>sütun</translation>
    </message>
    <message>
        <source>Default (front corner)</source>
        <translation>Varsayılan (ön köşe)</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Ön</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Üst</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Sol</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Sağ</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <source>&amp;Provider:</source>
        <translation>&amp;Sağlayıcı:</translation>
    </message>
    <message>
        <source>&amp;Base URL:</source>
        <translation>&amp;Temel URL:</translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation>&amp;Model:</translation>
    </message>
    <message>
        <source>API &amp;key:</source>
        <translation>API &amp;anahtarı:</translation>
    </message>
    <message>
        <source>&amp;Timeout:</source>
        <translation>&amp;Zaman aşımı:</translation>
    </message>
    <message>
        <source>Snapshot grid</source>
        <translation>Anlık görüntü ızgarası</translation>
    </message>
    <message>
        <source>&amp;Grid:</source>
        <translation>&amp;Izgara:</translation>
    </message>
    <message>
        <source>&amp;View:</source>
        <translation>Gö&amp;rünüm:</translation>
    </message>
    <message>
        <source>What the model is shown, and what the Labeling panel shows for every proposal.</source>
        <translation>Modele gösterilen ve Etiketleme panelinin her öneri için gösterdiği görüntü.</translation>
    </message>
    <message>
        <source>The offline labeler reads the simulated execution of each skill; it needs no network and no key.</source>
        <translation>Çevrimdışı etiketleyici her becerinin benzetimli yürütmesini okur; ağ ya da anahtar gerektirmez.</translation>
    </message>
    <message>
        <source>Empty: %1 is used (%2). Local servers need no key. Unless remembered, the key is kept for this session only.</source>
        <translation>Boş: %1 kullanılır (%2). Yerel sunucular anahtar gerektirmez. Hatırlanmadıkça anahtar yalnızca bu oturum için saklanır.</translation>
    </message>
    <message>
        <source>set in this session</source>
        <translation>bu oturumda ayarlandı</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>ayarlanmamış</translation>
    </message>
    <message>
        <source>System default (English)</source>
        <translation>Sistem varsayılanı (İngilizce)</translation>
    </message>
    <message>
        <source>A number key in the Skills list labels and &amp;moves on to the next unlabeled skill</source>
        <translation>Beceriler listesinde bir sayı tuşu etiketler ve sonraki etiketsiz beceriye &amp;geçer</translation>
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
    <message>
        <source>proposed: %1</source>
        <translation>önerilen: %1</translation>
    </message>
    <message>
        <source>proposed: (no schema label)</source>
        <translation>önerilen: (şema etiketi yok)</translation>
    </message>
    <message>
        <source>Proposed by %1 with confidence %2; accept or reject it in the Labeling panel.</source>
        <translation>%1 tarafından %2 güvenle önerildi; Etiketleme panelinde kabul edin ya da reddedin.</translation>
    </message>
</context>
<context>
    <name>sb::SkillsController</name>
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
        <source>Skill %1</source>
        <translation>Beceri %1</translation>
    </message>
    <message>
        <source>Skill %1 cannot be replayed: %2</source>
        <translation>Beceri %1 oynatılamıyor: %2</translation>
    </message>
    <message>
        <source>&amp;Export labels…</source>
        <translation>Etiketleri &amp;dışa aktar…</translation>
    </message>
    <message>
        <source>Skill %1 is shown by the gripper marker: %2</source>
        <translation>%1 becerisi tutucu işaretiyle gösteriliyor: %2</translation>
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
        <source>Label with…</source>
        <translation>Şununla etiketle…</translation>
    </message>
    <message>
        <source>Propose labels with the offline labeler or a vision-language model, for the selected skill or for all</source>
        <translation>Seçili beceri ya da tümü için çevrimdışı etiketleyiciyle veya bir görsel-dil modeliyle etiket öner</translation>
    </message>
    <message>
        <source>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: label the selected skill and move on</source>
        <translation>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: seçili beceriyi etiketle ve sonrakine geç</translation>
    </message>
    <message>
        <source>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: label the selected skill</source>
        <translation>&lt;b&gt;1&lt;/b&gt;–&lt;b&gt;9&lt;/b&gt;, &lt;b&gt;0&lt;/b&gt;: seçili beceriyi etiketle</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Enter&lt;/b&gt;: next unlabeled · &lt;b&gt;Delete&lt;/b&gt;: clear · double-click: type a label</source>
        <translation>&lt;br&gt;&lt;b&gt;Enter&lt;/b&gt;: sonraki etiketsiz · &lt;b&gt;Delete&lt;/b&gt;: sil · çift tık: etiket yaz</translation>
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
        <source>New from built-in kitchen</source>
        <translation>Yerleşik mutfaktan yeni</translation>
    </message>
    <message>
        <source>40 scripted demonstrations of the ten kitchen skills, in a new project</source>
        <translation>On mutfak becerisinin 40 betikli gösterimi, yeni bir projede</translation>
    </message>
    <message>
        <source>&lt;p&gt;Load demonstrations to see the kitchen, the robot and the demonstrations&apos; paths in 3D, with a timeline to play them back.&lt;/p&gt;&lt;p&gt;Open a folder of demonstrations (&lt;b&gt;File › Open data folder…&lt;/b&gt;), a single data file or a saved project, or make demonstrations with &lt;b&gt;New from built-in kitchen&lt;/b&gt;. You can also drop a folder or a file onto this window.&lt;/p&gt;&lt;p style=&quot;color:gray&quot;&gt;Supported: CSV/TSV (one demo per file, or a demo-id column), JSON and NumPy .npy.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Mutfağı, robotu ve gösterimlerin yollarını, onları oynatmak için bir zaman çizelgesiyle birlikte 3B olarak görmek için gösterimleri yükleyin.&lt;/p&gt;&lt;p&gt;Bir gösterim klasörü (&lt;b&gt;Dosya › Veri klasörü aç…&lt;/b&gt;), tek bir veri dosyası ya da kayıtlı bir proje açın veya &lt;b&gt;Yerleşik mutfaktan yeni&lt;/b&gt; ile gösterimler oluşturun. Bu pencereye bir klasör ya da dosya da bırakabilirsiniz.&lt;/p&gt;&lt;p style=&quot;color:gray&quot;&gt;Desteklenenler: CSV/TSV (dosya başına bir gösterim ya da bir gösterim kimliği sütunu), JSON ve NumPy .npy.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Recent projects&lt;/b&gt;</source>
        <translation>&lt;b&gt;Son projeler&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1  —  %2</source>
        <translation>%1  —  %2</translation>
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
        <source>Playback speed</source>
        <translation>Oynatma hızı</translation>
    </message>
    <message>
        <source>Time: click to go there (Left / Right: one sample)</source>
        <translation>Zaman: oraya gitmek için tıklayın (Sol / Sağ: bir örnek)</translation>
    </message>
</context>
<context>
    <name>sb::TrainingController</name>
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
    <message numerus="yes">
        <source>Dropped %n label proposal(s) of the previous skills.</source>
        <translation>
            <numerusform>Önceki becerilere ait %n etiket önerisi atıldı.</numerusform>
        </translation>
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
        <source>Watching the discovery submitted to the cluster in %1 again.</source>
        <translation>%1 içinde kümeye gönderilen keşif yeniden izleniyor.</translation>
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
    <message>
        <source>Not continued: %1.</source>
        <translation>Devam edilmedi: %1.</translation>
    </message>
    <message numerus="yes">
        <source>K = %1 is more than the %n demonstration(s): at most %n skill(s) can be found, and the other codes stay unused.</source>
        <translation>
            <numerusform>K = %1, %n gösterimden fazla: en çok %n beceri bulunabilir, diğer kodlar kullanılmadan kalır.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2 runs on disk</source>
        <translation>%1 / %2 çalıştırma diskte</translation>
    </message>
    <message>
        <source>Saved discovery in %1: %2 of %3 runs finished. Start continues from them.</source>
        <translation>%1 içinde kayıtlı keşif: %3 çalıştırmadan %2 tanesi bitti. Başlat onlardan devam eder.</translation>
    </message>
    <message numerus="yes">
        <source>Saved discovery: %n skill(s) found with K = %1 over %2 runs; results in %3.</source>
        <translation>
            <numerusform>Kayıtlı keşif: %2 çalıştırmada K = %1 ile %n beceri bulundu; sonuçlar %3 içinde.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run K = %1, seed %2 failed and takes no part in the selection: %3</source>
        <translation>K = %1, tohum %2 çalışması başarısız oldu ve seçime katılmıyor: %3</translation>
    </message>
    <message numerus="yes">
        <source>Submitted %n run(s) as Slurm job %1; the tasks&apos; logs go to %2.</source>
        <translation>
            <numerusform>%n eğitim Slurm işi %1 olarak gönderildi; görevlerin günlükleri %2 içine yazılıyor.</numerusform>
        </translation>
    </message>
    <message>
        <source>Slurm job %1 trains the runs; results in %2. Closing the window leaves it running: the project watches it again when reopened.</source>
        <translation>Slurm işi %1 eğitimleri yürütüyor; sonuçlar %2 içinde. Pencereyi kapatmak işi durdurmaz: proje yeniden açıldığında onu tekrar izler.</translation>
    </message>
    <message>
        <source>this computer</source>
        <translation>bu bilgisayar</translation>
    </message>
    <message>
        <source>Slurm cluster</source>
        <translation>Slurm kümesi</translation>
    </message>
    <message>
        <source>Train the runs here, or as the tasks of a Slurm job array</source>
        <translation>Eğitimleri burada ya da bir Slurm iş dizisinin görevleri olarak yürüt</translation>
    </message>
    <message>
        <source>Run on:</source>
        <translation>Çalıştırma yeri:</translation>
    </message>
    <message>
        <source>the cluster&apos;s default</source>
        <translation>kümenin varsayılanı</translation>
    </message>
    <message>
        <source>sbatch --partition</source>
        <translation>sbatch --partition</translation>
    </message>
    <message>
        <source>no cap</source>
        <translation>sınırsız</translation>
    </message>
    <message>
        <source>At most this many tasks run at once (--array=…%N)</source>
        <translation>Aynı anda en çok bu kadar görev çalışır (--array=…%N)</translation>
    </message>
    <message>
        <source>the partition&apos;s, e.g. 01:00:00</source>
        <translation>bölümünki, ör. 01:00:00</translation>
    </message>
    <message>
        <source>sbatch --time, per task; a task is warned a minute before it</source>
        <translation>sbatch --time, görev başına; görev bundan bir dakika önce uyarılır</translation>
    </message>
    <message>
        <source>the partition&apos;s, e.g. 4G</source>
        <translation>bölümünki, ör. 4G</translation>
    </message>
    <message>
        <source>sbatch --mem, per task</source>
        <translation>sbatch --mem, görev başına</translation>
    </message>
    <message>
        <source>More sbatch options, separated by spaces</source>
        <translation>Boşlukla ayrılmış ek sbatch seçenekleri</translation>
    </message>
    <message>
        <source>the project&apos;s discovery folder</source>
        <translation>projenin keşif klasörü</translation>
    </message>
    <message>
        <source>A folder every node of the cluster can read and write: the fold&apos;s files, the tasks&apos; results and logs go there</source>
        <translation>Kümenin her düğümünün okuyup yazabildiği bir klasör: katlamanın dosyaları, görevlerin sonuçları ve günlükleri oraya yazılır</translation>
    </message>
    <message>
        <source>Choose the shared folder</source>
        <translation>Paylaşılan klasörü seç</translation>
    </message>
    <message>
        <source>Shared folder</source>
        <translation>Paylaşılan klasör</translation>
    </message>
    <message>
        <source>Partition:</source>
        <translation>Bölüm:</translation>
    </message>
    <message>
        <source>Tasks at once:</source>
        <translation>Aynı anda görev:</translation>
    </message>
    <message>
        <source>Time limit:</source>
        <translation>Süre sınırı:</translation>
    </message>
    <message>
        <source>Memory:</source>
        <translation>Bellek:</translation>
    </message>
    <message>
        <source>sbatch options:</source>
        <translation>sbatch seçenekleri:</translation>
    </message>
    <message>
        <source>Shared folder:</source>
        <translation>Paylaşılan klasör:</translation>
    </message>
    <message>
        <source>Slurm: %1.</source>
        <translation>Slurm: %1.</translation>
    </message>
    <message>
        <source>The cluster&apos;s tasks run skillbench-cli, which is not at %1.</source>
        <translation>Kümenin görevleri skillbench-cli çalıştırır, ancak %1 konumunda yok.</translation>
    </message>
    <message>
        <source>The cluster fold in %1 is not watched: %2</source>
        <translation>%1 içindeki küme katlaması izlenmiyor: %2</translation>
    </message>
    <message>
        <source>Watching the cluster fold in %1: %2 of %3 runs are done.</source>
        <translation>%1 içindeki küme katlaması izleniyor: %3 eğitimin %2 tanesi bitti.</translation>
    </message>
    <message numerus="yes">
        <source>Submitting %n run(s) to Slurm; the fold&apos;s files go to %1.</source>
        <translation>
            <numerusform>%n eğitim Slurm&apos;e gönderiliyor; katlamanın dosyaları %1 içine yazılıyor.</numerusform>
        </translation>
    </message>
    <message>
        <source>Stop watching; the cluster&apos;s jobs keep running</source>
        <translation>İzlemeyi bırak; kümedeki işler çalışmaya devam eder</translation>
    </message>
    <message>
        <source>Stopped watching the cluster fold in %1; its jobs keep running. Start, or reopening the project, watches it again.</source>
        <translation>%1 içindeki küme katlamasını izleme bırakıldı; işleri çalışmaya devam ediyor. Başlat ya da projeyi yeniden açmak onu tekrar izler.</translation>
    </message>
    <message>
        <source>Stopped watching the cluster fold in %1; its jobs keep running (scancel %2 cancels them). Start, or reopening the project, watches it again.</source>
        <translation>%1 içindeki küme katlamasını izleme bırakıldı; işleri çalışmaya devam ediyor (scancel %2 onları iptal eder). Başlat ya da projeyi yeniden açmak onu tekrar izler.</translation>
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
    <message>
        <source>Cluster: submitting …</source>
        <translation>Küme: gönderiliyor …</translation>
    </message>
    <message>
        <source>Cluster: %1 running, %2 waiting</source>
        <translation>Küme: %1 çalışıyor, %2 bekliyor</translation>
    </message>
    <message numerus="yes">
        <source>, %n resubmitted</source>
        <translation>
            <numerusform>, %n yeniden gönderildi</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n başarısız</numerusform>
        </translation>
    </message>
    <message>
        <source>%v of %m running</source>
        <translation>%m görevden %v tanesi çalışıyor</translation>
    </message>
    <message>
        <source>%1/%2 runs done · ETA %3</source>
        <translation>%1/%2 eğitim bitti · kalan %3</translation>
    </message>
</context>
</TS>
