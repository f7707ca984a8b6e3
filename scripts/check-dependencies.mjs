// `npm run audit`: what the app ships from npm. Fails (exit 1) when package.json lists a runtime
// dependency outside ALLOWED_RUNTIME_DEPENDENCIES or not pinned to the exact version the lockfile
// holds, when `npm audit --omit=dev` reports a high or critical advisory, or when the registry
// cannot be reached or gives no report. A registry that has no advisory service at all (it answers
// 405 Method Not Allowed) is said loudly, with the packages left unaudited, and fails only with
// --require-advisories (or REQUIRE_ADVISORIES=1): an audit that asked nobody never reads as clean.

import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

/** Runtime dependencies the app may ship, and what for. */
const ALLOWED_RUNTIME_DEPENDENCIES = {
  mediabunny: 'muxes "Save video" into WebM or MP4; loaded only when a video is first saved',
};
const RUNTIME_FIELDS = ['dependencies', 'optionalDependencies', 'peerDependencies', 'bundleDependencies'];
const SEVERITIES = ['info', 'low', 'moderate', 'high', 'critical'];
const FAILING_SEVERITIES = ['high', 'critical'];
const EXACT_VERSION = /^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$/;
const NPM_TIMEOUT_MS = 120_000;
const requireAdvisories = process.argv.includes('--require-advisories') || process.env.REQUIRE_ADVISORIES === '1';

const failures = [];
const warnings = [];

/** Runs npm with `args`; its exit status, stdout and stderr (a spawn error counts as stderr). */
function npm(args) {
  const result = spawnSync('npm', args, {
    cwd: new URL('..', import.meta.url),
    encoding: 'utf8',
    timeout: NPM_TIMEOUT_MS,
    shell: process.platform === 'win32',
  });
  const stderr = [result.stderr, result.error?.message].filter(Boolean).join('\n');
  return { status: result.status, stdout: result.stdout ?? '', stderr };
}

const firstLines = (text) => text.trim().split('\n').slice(0, 4).join(' / ') || '(no output)';
const readJson = (path) => JSON.parse(readFileSync(new URL(path, import.meta.url), 'utf8'));

// Runtime dependencies: the allow-list is the policy, and each is pinned to what the lockfile holds.
const manifest = readJson('../package.json');
const lock = readJson('../package-lock.json');
const runtime = RUNTIME_FIELDS.flatMap((field) => {
  const value = manifest[field] ?? {};
  return Array.isArray(value)
    ? value.map((name) => ({ name, field, wanted: null }))
    : Object.entries(value).map(([name, wanted]) => ({ name, field, wanted }));
});
console.log(
  `runtime dependencies in package.json: ${runtime.length ? runtime.map((d) => `${d.name}@${d.wanted} (${d.field})`).join(', ') : 'none'}`,
);
for (const { name, field, wanted } of runtime) {
  if (!Object.hasOwn(ALLOWED_RUNTIME_DEPENDENCIES, name)) {
    failures.push(`${name} (${field}) is not in ALLOWED_RUNTIME_DEPENDENCIES`);
    continue;
  }
  const locked = lock.packages?.[`node_modules/${name}`]?.version;
  if (!EXACT_VERSION.test(String(wanted))) failures.push(`${name} is not pinned to an exact version: "${wanted}"`);
  else if (locked !== wanted) failures.push(`${name} is pinned to ${wanted} but the lockfile holds ${locked}`);
}

// What ships: every package of the lockfile that is not for development alone.
const shipped = Object.entries(lock.packages ?? {})
  .filter(([path, entry]) => path.startsWith('node_modules/') && !entry.dev)
  .map(([path, entry]) => `${path.slice(path.lastIndexOf('node_modules/') + 13)}@${entry.version} (${entry.license})`);
console.log(`packages outside development: ${shipped.length ? shipped.join(', ') : 'none'}`);

const ping = npm(['ping']);
if (ping.status === 0) console.log('npm registry: reachable');
else failures.push(`the npm registry cannot be reached (npm ping: ${firstLines(ping.stderr)})`);

// The advisories of what ships. With nothing to audit npm asks nobody, and says so here.
if (shipped.length === 0) {
  console.log('npm audit --omit=dev: nothing ships from npm, so there is nothing to ask about');
} else {
  const audit = npm(['audit', '--omit=dev', '--json']);
  let report = null;
  try {
    report = JSON.parse(audit.stdout);
  } catch {
    failures.push(`npm audit gave no report (exit ${audit.status}): ${firstLines(audit.stderr)}`);
  }
  const counts = report?.metadata?.vulnerabilities;
  const noAdvisoryService = report?.statusCode === 405 || /\b405 Method Not Allowed\b/.test(report?.message ?? '');
  if (report && noAdvisoryService) {
    const registry = firstLines(npm(['config', 'get', 'registry']).stdout);
    const allowed = [report.headers?.allow ?? []].flat().join(', ') || 'not said';
    const note =
      `advisories NOT CHECKED: ${registry} answers 405 Method Not Allowed (it allows ${allowed}) to ` +
      `${report.method ?? 'POST'} ${report.uri ?? 'the advisory endpoint'}, so it offers no advisory database. ` +
      `Unaudited: ${shipped.join(', ')}. Where the registry has an advisory service, ` +
      '`npm run audit -- --require-advisories` checks them and fails unless advisories really came back.';
    (requireAdvisories ? failures : warnings).push(note);
  } else if (report && (report.error || !counts)) {
    const why =
      [report.message, report.error?.summary, report.error?.code].filter(Boolean).join('; ') ||
      firstLines(audit.stderr);
    failures.push(`npm audit could not get advisories from the registry: ${why}`);
  } else if (counts) {
    console.log(`npm audit --omit=dev: ${SEVERITIES.map((s) => `${counts[s] ?? 0} ${s}`).join(', ')}`);
    const flagged = Object.entries(report.vulnerabilities ?? {}).filter(([, finding]) =>
      FAILING_SEVERITIES.includes(finding.severity),
    );
    const failing = FAILING_SEVERITIES.reduce((n, s) => n + (counts[s] ?? 0), 0);
    if (failing > 0) {
      const names = flagged.map(([name, finding]) => `${name} (${finding.severity})`).join(', ');
      failures.push(`${failing} high or critical advisories in what ships: ${names || 'run npm audit --omit=dev'}`);
    }
  }
}

for (const warning of warnings) console.warn(`WARNING: ${warning}`);
if (failures.length > 0) {
  console.error(`dependency check failed:\n  ${failures.join('\n  ')}`);
  process.exit(1);
}
console.log(
  warnings.length ? 'dependency check passed, WITHOUT an advisory audit (see the warning)' : 'dependency check passed',
);
