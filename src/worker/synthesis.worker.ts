/// <reference lib="webworker" />
import { SynthesisWorkerHandler } from './synthesisWorkerHandler';

// The message loop only: all logic is in SynthesisWorkerHandler (tested in Node).
const scope = self as unknown as DedicatedWorkerGlobalScope;
const handler = new SynthesisWorkerHandler((reply, transfer) => scope.postMessage(reply, transfer ?? []));
scope.onmessage = (event: MessageEvent) => handler.handle(event.data);
