// SPDX-License-Identifier: BSD-3-Clause
// What vtkSetMacro does, for a field of the fl parameter struct a filter
// owns: the filters keep their settings in that struct (one home per
// parameter, defaults from fl) and their setters write its fields through
// this. Not installed, not wrapped.
#ifndef vtkFeatureLinesSetField_h
#define vtkFeatureLinesSetField_h

#include <vtkObject.h>

/// field = value (converted to the field's type); object->Modified() when
/// that changed it.
template <typename Field, typename Value>
void vtkFeatureLinesSetField(vtkObject* object, Field& field, const Value& value)
{
  const auto converted = static_cast<Field>(value);
  if (!(field == converted))
  {
    field = converted;
    object->Modified();
  }
}

#endif
