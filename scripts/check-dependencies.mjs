// `npm run audit`: what the app ships from npm. Fails (exit 1) when package.json lists a runtime
// dependency outside ALLOWED_RUNTIME_DEPENDENCIES, when `npm audit --omit=dev` reports a high or
// critical advisory, or when the registry cannot be asked: an audit that reached nobody must not
// read as a clean one. Prints what it found either way.

import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

/** Runtime dependencies the app may ship. None: every package npm installs is for building and testing. */
const ALLOWED_RUNTIME_DEPENDENCIES = [];
const RUNTIME_FIELDS = ['dependencies', 'optionalDependencies', 'peerDependencies', 'bundleDependencies'];
const SEVERITIES = ['info', 'low', 'moderate', 'high', 'critical'];
const FAILING_SEVERITIES = ['high', 'critical'];
const NPM_TIMEOUT_MS = 120_000;

const failures = [];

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

// Runtime dependencies: the allow-list is the whole policy, so any other name fails.
const manifest = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));
const runtime = RUNTIME_FIELDS.flatMap((field) => {
  const value = manifest[field] ?? {};
  return (Array.isArray(value) ? value : Object.keys(value)).map((name) => ({ name, field }));
});
console.log(
  `runtime dependencies in package.json: ${runtime.length ? runtime.map((d) => `${d.name} (${d.field})`).join(', ') : 'none'}`,
);
for (const { name, field } of runtime) {
  if (!ALLOWED_RUNTIME_DEPENDENCIES.includes(name))
    failures.push(`${name} (${field}) is not in ALLOWED_RUNTIME_DEPENDENCIES`);
}

// The registry: with no runtime package npm audit asks it nothing, so ask it directly.
const ping = npm(['ping']);
if (ping.status === 0) console.log('npm registry: reachable');
else failures.push(`the npm registry cannot be reached (npm ping: ${firstLines(ping.stderr)})`);

// The audit of what ships.
const audit = npm(['audit', '--omit=dev', '--json']);
let report = null;
try {
  report = JSON.parse(audit.stdout);
} catch {
  failures.push(`npm audit gave no report (exit ${audit.status}): ${firstLines(audit.stderr)}`);
}
const counts = report?.metadata?.vulnerabilities;
if (report && (report.error || !counts)) {
  const why =
    [report.message, report.error?.summary, report.error?.code].filter(Boolean).join('; ') || firstLines(audit.stderr);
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

if (failures.length > 0) {
  console.error(`dependency check failed:\n  ${failures.join('\n  ')}`);
  process.exit(1);
}
console.log('dependency check passed');
