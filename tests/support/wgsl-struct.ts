// Reads a struct out of WGSL source and lays it out with WGSL's uniform-buffer rules (size and
// alignment per type, struct size rounded to the largest alignment), for layout tests.

export interface WgslField {
  readonly name: string;
  readonly type: string;
  readonly offset: number;
  readonly size: number;
}

const TYPES: Record<string, { size: number; align: number }> = {
  f32: { size: 4, align: 4 },
  u32: { size: 4, align: 4 },
  i32: { size: 4, align: 4 },
  vec2f: { size: 8, align: 8 },
  vec3f: { size: 12, align: 16 },
  vec4f: { size: 16, align: 16 },
  mat3x3f: { size: 48, align: 16 },
  mat4x4f: { size: 64, align: 16 },
};

export function wgslStructLayout(source: string, name: string): { fields: WgslField[]; size: number } {
  const match = new RegExp(`struct\\s+${name}\\s*\\{([^}]*)\\}`).exec(source);
  if (!match?.[1]) throw new Error(`struct ${name} not found`);
  const body = match[1].replace(/\/\/[^\n]*/g, '');
  let offset = 0;
  let maxAlign = 1;
  const fields: WgslField[] = [];
  for (const declaration of body.split(',')) {
    const field = /^\s*(\w+)\s*:\s*(\w+)\s*$/.exec(declaration);
    if (!field) {
      if (declaration.trim() !== '') throw new Error(`cannot read field "${declaration.trim()}"`);
      continue;
    }
    const [, fieldName = '', type = ''] = field;
    const layout = TYPES[type];
    if (!layout) throw new Error(`unknown WGSL type ${type}`);
    offset = Math.ceil(offset / layout.align) * layout.align;
    fields.push({ name: fieldName, type, offset, size: layout.size });
    offset += layout.size;
    maxAlign = Math.max(maxAlign, layout.align);
  }
  return { fields, size: Math.ceil(offset / maxAlign) * maxAlign };
}

/** `const NAME: u32 = 3u;` declarations whose name starts with (or is) `prefix`, as name → value. */
export function wgslConstants(source: string, prefix: string): Map<string, number> {
  const found = new Map<string, number>();
  const pattern = new RegExp(`const\\s+(${prefix}\\w*)\\s*:\\s*\\w+\\s*=\\s*(\\d+)u?\\s*;`, 'g');
  for (const m of source.matchAll(pattern)) found.set(m[1] ?? '', Number(m[2]));
  return found;
}
