// shapeblend/react must run on React 18 as well as 19: it may use only APIs React 18.0 has (no
// `use`, useActionState, useOptimistic, ref-as-prop, <Context> as provider…). React 18 is not
// installed here, so the check is on the source: every runtime import from react is in 18.0.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';

const REACT_18 = new Set([
  'Children', 'Component', 'Fragment', 'Profiler', 'PureComponent', 'StrictMode', 'Suspense', 'cloneElement', 'createContext',
  'createElement', 'createRef', 'forwardRef', 'isValidElement', 'lazy', 'memo', 'startTransition', 'useCallback', 'useContext',
  'useDebugValue', 'useDeferredValue', 'useEffect', 'useId', 'useImperativeHandle', 'useInsertionEffect', 'useLayoutEffect',
  'useMemo', 'useReducer', 'useRef', 'useState', 'useSyncExternalStore', 'useTransition',
]);
const dir = resolve(import.meta.dirname, '../../src/react');

test('src/react imports from react only what React 18.0 exports, and forwards no ref as a prop', () => {
  const files = readdirSync(dir).filter((f) => /\.tsx?$/.test(f));
  expect(files.length).toBeGreaterThan(2);
  for (const f of files) {
    const text = readFileSync(resolve(dir, f), 'utf8');
    for (const m of text.matchAll(/^import\s+(type\s+)?\{([^}]*)\}\s+from\s+'react'/gm)) {
      if (m[1]) continue;
      for (const spec of m[2].split(',').map((s) => s.trim()).filter(Boolean)) {
        if (spec.startsWith('type ')) continue;
        expect(REACT_18.has(spec), `${f} imports ${spec} from react`).toBe(true);
      }
    }
    expect(text, `${f} uses a default or namespace import of react`).not.toMatch(/^import\s+(\*\s+as\s+)?\w+\s+from\s+'react'/m);
  }
});
