// GPU objects made once per pair of keys (a texture and a filter, a texture and a view format) and
// kept: the first ask makes one, every later ask gets the same object. Keyed first by an object
// in a WeakMap, so that a destroyed texture's objects go with it.

/** The object kept under (`outer`, `inner`) in `kept`, made by `make` on the first ask. */
export function keptObject<Outer extends object, Inner, Value>(
  kept: WeakMap<Outer, Map<Inner, Value>>,
  outer: Outer,
  inner: Inner,
  make: () => Value,
): Value {
  let values = kept.get(outer);
  if (!values) {
    values = new Map();
    kept.set(outer, values);
  }
  let value = values.get(inner);
  if (value === undefined) {
    value = make();
    values.set(inner, value);
  }
  return value;
}
