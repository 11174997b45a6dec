/**
 * Property tests run with a fixed seed so that CI is repeatable; `FC_SEED=random npm run test:unit`
 * explores new cases (fast-check prints the seed of any failure, to replay with FC_SEED=<seed>).
 */
import fc from 'fast-check';

const requested = process.env.FC_SEED;
if (requested !== 'random') {
  fc.configureGlobal({ seed: requested ? Number(requested) : 20261213 });
}
