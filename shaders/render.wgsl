// Fragment entry of the torus pass: one primary ray per pixel centre, traced in the torus frame,
// then shaded or written as a debug view (no gamma for debug views, see the scene contract).
// The only function that reads uniforms and textures.

// Pipeline constant: trace with the closed-form baseline instead of the robust solver.
override CLASSIC_SOLVER: bool = false;

fn traceTorus(ray: TraceRay) -> TorusHit {
  if (CLASSIC_SOLVER) {
    let t = classicTorusIntersect(frame.eyeInObject * frame.majorRadius, ray.dir,
                                  vec2f(frame.majorRadius, frame.minorRadius * frame.majorRadius));
    return TorusHit(t > 0.0, ray.tMin + t / frame.majorRadius);
  }
  return intersectTorus(ray, frame.minorRadius);
}

fn missColour(view: u32) -> vec4f {
  switch view {
    case VIEW_SHADED: { return vec4f(encodeSrgb(frame.background), 1.0); }
    case VIEW_UV: { return vec4f(0.0, 0.0, 1.0, 1.0); }
    default: { return vec4f(0.0, 0.0, 0.0, 1.0); }
  }
}

@fragment
fn fragmentMain(@builtin(position) fragCoord: vec4f) -> @location(0) vec4f {
  let ray = primaryRay(fragCoord.xy, frame.viewportSize, vec2f(frame.tanHalfFovX, frame.tanHalfFovY),
                       frame.cameraRight, frame.cameraUp, frame.cameraForward, frame.centreInCamera);
  let hit = traceTorus(ray);
  if (!hit.found) {
    return missColour(frame.view);
  }
  let hitPos = ray.origin + hit.t * ray.dir;
  let normal = torusNormal(hitPos);
  switch frame.view {
    case VIEW_NORMAL: {
      return vec4f(0.5 * (frame.worldFromObject * normal) + 0.5, 1.0);
    }
    case VIEW_MASK: {
      return vec4f(1.0);
    }
    case VIEW_UV: {
      return vec4f(torusUv(torusAngles(hitPos)), 0.0, 1.0);
    }
    case VIEW_DEPTH: {
      let distance = (hit.t - ray.tMin) * frame.majorRadius;
      return vec4f(vec3f(distance / (distance + 1.0)), 1.0);
    }
    default: {
      var albedo = frame.albedo;
      if ((frame.flags & FLAG_TEXTURE) != 0u) {
        let uv = torusUv(torusAngles(hitPos));
        albedo = textureSampleLevel(patternTexture, patternSampler, uv * frame.textureRepeat, 0.0).rgb;
      }
      // Seen from inside the tube, light the side that faces the eye.
      let facing = select(normal, -normal, dot(normal, ray.dir) > 0.0);
      return vec4f(encodeSrgb(shadeDiffuse(albedo, facing, frame.lightInObject, frame.ambient)), 1.0);
    }
  }
}
