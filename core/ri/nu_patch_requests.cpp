// NuPatch nu uorder [uknot] umin umax nv vorder [vknot] vmin vmax ...parameterlist...
// (core/geometry/nu_patch.h builds it).
#include "core/geometry/nu_patch.h"
#include "core/ri/context.h"
#include "core/ri/request_args.h"

namespace reyes {

namespace {

// The next value alone as a number (a lone number or a one-element array).
double single(RequestArgs& args, const std::string& what) {
  const Value& v = args.value(what);
  if (v.kind == Value::Kind::Number) return v.number;
  if (v.kind == Value::Kind::NumberArray && v.numbers.size() == 1) return v.numbers[0];
  args.fail(v.loc, "expected " + what + " (a number), got " + v.describe());
}

}  // namespace

void RiContext::nuPatch(RequestArgs& args) {
  NuPatchDirection u, v;
  for (NuPatchDirection* d : {&u, &v}) {
    const std::string name = d == &u ? "u" : "v";
    d->n = args.integer("n" + name);
    d->order = args.integer(name + "order");
    d->knots = args.numberArray(name + "knot");
    d->min = single(args, name + "min");
    d->max = single(args, name + "max");
  }
  ParamList params = args.params();
  addPrimitive(args, params, [&](const PrimitiveSetup& setup, SurfaceList& built) {
    makeNuPatch(setup, u, v, params, built);
  });
}

}  // namespace reyes
