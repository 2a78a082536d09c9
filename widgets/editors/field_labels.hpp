#pragma once
// The words a panel shows for each of its number fields, for messages that name a field:
// "v max (m/s): must be > 0", not the code name "v_max".
#include <QString>

namespace wmr::widgets {

// The label of the field `name` (an object name of a NumberField); the name itself when it
// already is what the panel shows (q11, dt, N, alpha).
QString fieldLabel(const QString& name);

}  // namespace wmr::widgets
