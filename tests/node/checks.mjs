// What the node checks share: failures are collected, not thrown, so one run lists them all.

const failures = [];

// Returns `condition`, so that a caller can skip what depends on it.
export function check(condition, what) {
  if (!condition) failures.push(what);
  return condition;
}

// Runs the check `main` and exits: 0 with "OK", 1 listing every failure (an exception is one).
export async function runChecks(main) {
  try {
    await main();
  } catch (error) {
    failures.push(`exception: ${error?.stack ?? error}`);
  }
  if (failures.length > 0) {
    console.error(`FAILED (${failures.length}):\n  ${failures.join("\n  ")}`);
    process.exit(1);
  }
  console.log("OK");
}
