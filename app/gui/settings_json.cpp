#include "app/gui/settings_json.hpp"

#include <QFile>
#include <QStringList>
#include <QtDebug>

#include <nlohmann/json.hpp>

#include "core/util/json_io.hpp"

namespace wmr::gui {

namespace {

// One flat object keyed by QSettings' own "group/key" names, in QSettings' (sorted) order.
// Byte arrays (the window's geometry and dock state) are {"base64": "..."}.
json::Ordered toJson(const QVariant& v) {
  switch (v.typeId()) {
    case QMetaType::Bool:
      return v.toBool();
    case QMetaType::Int:
    case QMetaType::LongLong:
    case QMetaType::UInt:
    case QMetaType::ULongLong:
      return v.toLongLong();
    case QMetaType::Double:
    case QMetaType::Float:
      return v.toDouble();
    case QMetaType::QByteArray:
      return {{"base64", v.toByteArray().toBase64().toStdString()}};
    case QMetaType::QStringList: {
      json::Ordered list = json::Ordered::array();
      for (const QString& s : v.toStringList()) list.push_back(s.toStdString());
      return list;
    }
    default:
      return v.toString().toStdString();
  }
}

QVariant fromJson(const json::Document& j) {
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number_integer()) {
    const auto n = j.get<long long>();
    return n >= INT_MIN && n <= INT_MAX ? QVariant(int(n)) : QVariant(n);
  }
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) return QString::fromStdString(j.get<std::string>());
  if (j.is_object() && j.size() == 1 && j.contains("base64") && j["base64"].is_string())
    return QByteArray::fromBase64(QByteArray::fromStdString(j["base64"].get<std::string>()));
  if (j.is_array()) {
    QStringList list;
    for (const auto& e : j) list << (e.is_string() ? QString::fromStdString(e.get<std::string>()) : QString());
    return list;
  }
  return {};
}

bool read(QIODevice& device, QSettings::SettingsMap& map) {
  const QByteArray bytes = device.readAll();
  if (bytes.trimmed().isEmpty()) return true;  // a new file
  try {
    const json::Document doc = json::parse(bytes.toStdString());
    if (!doc.is_object()) throw json::ParseError("", "the settings must be a JSON object");
    for (const auto& [key, value] : doc.items()) map.insert(QString::fromStdString(key), fromJson(value));
    return true;
  } catch (const json::ParseError& e) {
    // Kept beside, so that the settings written next do not lose what the user had.
    const auto* file = qobject_cast<const QFile*>(&device);
    const QString name = file ? file->fileName() : QStringLiteral("(settings)");
    if (file) QFile::copy(name, name + ".broken");
    qWarning("wmr-nmpc: ignoring the settings in %s (kept as %s.broken): %s", qPrintable(name),
             qPrintable(name), e.what());
    return false;
  }
}

bool write(QIODevice& device, const QSettings::SettingsMap& map) {
  json::Ordered doc = json::Ordered::object();
  for (auto it = map.begin(); it != map.end(); ++it) doc[it.key().toStdString()] = toJson(it.value());
  const std::string text = json::write(doc) + "\n";
  return device.write(text.data(), qint64(text.size())) == qint64(text.size());
}

}  // namespace

QSettings::Format jsonSettingsFormat() {
  static const QSettings::Format format = QSettings::registerFormat("json", read, write);
  return format;
}

void useJsonSettings() { QSettings::setDefaultFormat(jsonSettingsFormat()); }

}  // namespace wmr::gui
